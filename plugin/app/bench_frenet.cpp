#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <random>

#include "plugin/app/bench.h"
#include "plugin/geometry/curves.h"
#include "plugin/geometry/frenet.h"
#include "plugin/geometry/path_matcher.h"

namespace ft {
namespace {

double Median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

}  // namespace

nlohmann::json BenchFrenet(const BenchFrenetOptions& o) {
  using Clock = std::chrono::steady_clock;
  const auto t_build = Clock::now();
  const ReferenceLine line = ReferenceLine::FromPolyline(Points(IntegrateProfile(RandomRoad(o.length, 1), 2.0)));
  const PathMatcher matcher(line);
  const double build_ms = std::chrono::duration<double, std::milli>(Clock::now() - t_build).count();

  // Warm: a vehicle weaving +-2 m about the line at 15 m/s, 10 Hz; each query starts from the last s.
  std::vector<CartesianState> warm_states;
  for (double s = 1.0; s < line.length() - 1.0; s += 1.5) {
    const ReferencePoint r = line.At(s);
    const double l = 2.0 * std::sin(s / 40.0);
    CartesianState c;
    c.x = r.x - l * std::sin(r.theta);
    c.y = r.y + l * std::cos(r.theta);
    c.theta = r.theta + 0.05 * std::cos(s / 40.0);
    c.v = 15.0;
    c.kappa = r.kappa;
    warm_states.push_back(c);
  }
  // Cold: random points within 3 m of the line, no hint.
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> S(0.0, line.length()), L(-3.0, 3.0);
  std::vector<CartesianState> cold_states(4096);
  for (auto& c : cold_states) {
    const ReferencePoint r = line.At(S(rng));
    const double l = L(rng);
    c.x = r.x - l * std::sin(r.theta);
    c.y = r.y + l * std::cos(r.theta);
    c.theta = r.theta;
    c.v = 10.0;
  }

  double sink = 0.0;  // keeps the optimiser from dropping the work
  std::vector<double> warm_ns, cold_ns;
  for (int rep = 0; rep < o.repeats; ++rep) {
    double hint = 0.0;
    size_t i = 0;
    const auto t0 = Clock::now();
    for (long q = 0; q < o.queries; ++q) {
      const CartesianState& c = warm_states[i];
      const MatchResult m = matcher.Match({c.x, c.y}, c.theta, hint);
      const FrenetState f = ToFrenet(m.ref, c);
      sink += f.l + f.s_dot;
      hint = m.ref.s;
      if (++i == warm_states.size()) {
        i = 0;
        hint = 0.0;
      }
    }
    warm_ns.push_back(std::chrono::duration<double, std::nano>(Clock::now() - t0).count() / static_cast<double>(o.queries));

    const long cold_queries = std::max(1L, o.queries / 10);
    const auto t1 = Clock::now();
    for (long q = 0; q < cold_queries; ++q) {
      const CartesianState& c = cold_states[static_cast<size_t>(q) % cold_states.size()];
      const MatchResult m = matcher.MatchGlobal({c.x, c.y}, c.theta);
      const FrenetState f = ToFrenet(m.ref, c);
      sink += f.l;
    }
    cold_ns.push_back(std::chrono::duration<double, std::nano>(Clock::now() - t1).count() / static_cast<double>(cold_queries));
  }
  nlohmann::json out;
  out["ns_per_query_warm"] = Median(warm_ns);
  out["ns_per_query_cold"] = Median(cold_ns);
  out["reference_length_m"] = line.length();
  out["reference_build_ms"] = build_ms;
  out["queries_warm"] = o.queries;
  out["repeats"] = o.repeats;
  out["checksum"] = sink;
  std::printf("bench frenet: reference %.0f m (built in %.0f ms, %d spans)\n", line.length(), build_ms,
              line.span_count());
  std::printf("  warm (match from previous s + ToFrenet): %.0f ns per query\n", Median(warm_ns));
  std::printf("  cold (global match + ToFrenet):          %.0f ns per query\n", Median(cold_ns));
  return out;
}

}  // namespace ft
