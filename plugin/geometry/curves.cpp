#include "plugin/geometry/curves.h"

#include <cmath>
#include <random>
#include <algorithm>
#include <stdexcept>

#include "common/errors.h"
#include "common/math.h"

namespace ft {
namespace {
}

std::vector<CurvaturePiece> Turn(double radius, double angle, double transition) {
  const double k = (angle >= 0 ? 1.0 : -1.0) / radius;
  const double arc = std::abs(angle) - std::abs(k) * transition;  // each clothoid turns by k * transition / 2
  if (arc < 0) throw std::invalid_argument("Turn: transitions longer than the turn");
  std::vector<CurvaturePiece> out;
  if (transition > 0) out.push_back({transition, 0.0, k});
  if (arc > 0) out.push_back({arc * radius, k, k});
  if (transition > 0) out.push_back({transition, k, 0.0});
  return out;
}

std::vector<CurveSample> IntegrateProfile(const std::vector<CurvaturePiece>& pieces, double spacing,
                                          Eigen::Vector2d start, double theta0) {
  // Exact heading (curvature is linear per piece); position by Simpson's rule on fine sub-steps.
  std::vector<CurveSample> out;
  double s = 0.0, theta = theta0;
  Eigen::Vector2d p = start;
  const double fine = std::min(spacing, 0.01);
  out.push_back({0.0, p, theta, pieces.empty() ? 0.0 : pieces.front().k0});
  double next = spacing;
  for (const CurvaturePiece& piece : pieces) {
    const int n = std::max(1, static_cast<int>(std::ceil(piece.length / fine)));
    const double h = piece.length / n;
    const double dk = (piece.k1 - piece.k0) / piece.length;
    for (int i = 0; i < n; ++i) {
      const double a = i * h;
      const auto heading = [&](double x) {
        const double k_a = piece.k0 + dk * a;
        const double d = x - a;
        return theta + k_a * d + 0.5 * dk * d * d;
      };
      const double t0 = heading(a), tm = heading(a + 0.5 * h), t1 = heading(a + h);
      p += h / 6.0 * (Eigen::Vector2d(std::cos(t0), std::sin(t0)) + 4.0 * Eigen::Vector2d(std::cos(tm), std::sin(tm)) +
                      Eigen::Vector2d(std::cos(t1), std::sin(t1)));
      theta = t1;
      s += h;
      if (s >= next - 1e-9) {
        out.push_back({s, p, theta, piece.k0 + dk * (a + h)});
        next += spacing;
      }
    }
  }
  if (out.back().s < s - 1e-9) out.push_back({s, p, theta, pieces.back().k1});
  return out;
}

std::vector<Eigen::Vector2d> Points(const std::vector<CurveSample>& samples) {
  std::vector<Eigen::Vector2d> out;
  out.reserve(samples.size());
  for (const auto& c : samples) out.push_back(c.p);
  return out;
}

const std::vector<std::string>& BuiltinProfileNames() {
  static const std::vector<std::string> names{"clothoid_road", "tight_course", "hairpin"};
  return names;
}

std::vector<CurvaturePiece> BuiltinProfile(const std::string& name) {
  std::vector<CurvaturePiece> p;
  const auto add = [&](const std::vector<CurvaturePiece>& more) { p.insert(p.end(), more.begin(), more.end()); };
  const double deg = kPi / 180.0;
  if (name == "clothoid_road") {
    add({{60.0, 0.0, 0.0}});
    add(Turn(50.0, 90 * deg, 25.0));
    add({{40.0, 0.0, 0.0}});
    add(Turn(30.0, -120 * deg, 20.0));
    add(Turn(25.0, 100 * deg, 20.0));  // S-bend: right then left without a straight
    add({{50.0, 0.0, 0.0}});
    add(Turn(50.0, -60 * deg, 25.0));
    add(Turn(30.0, 80 * deg, 20.0));
    add({{80.0, 0.0, 0.0}});
    add(Turn(25.0, -90 * deg, 15.0));
    add({{60.0, 0.0, 0.0}});
  } else if (name == "tight_course") {
    add({{30.0, 0.0, 0.0}});
    add(Turn(8.0, 90 * deg, 6.0));
    add({{15.0, 0.0, 0.0}});
    add(Turn(8.0, -90 * deg, 6.0));
    add({{10.0, 0.0, 0.0}});
    add(Turn(8.0, 180 * deg, 8.0));
    add({{20.0, 0.0, 0.0}});
    add(Turn(10.0, -135 * deg, 8.0));
    add({{30.0, 0.0, 0.0}});
  } else if (name == "hairpin") {
    add({{60.0, 0.0, 0.0}});
    add({{6.0 * kPi, 1.0 / 6.0, 1.0 / 6.0}});
    add({{60.0, 0.0, 0.0}});
  } else {
    throw InputError("unknown built-in path '" + name + "' (known: clothoid_road, tight_course, hairpin)");
  }
  return p;
}

std::vector<CurvaturePiece> RandomRoad(double length, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  const auto uniform = [&](double lo, double hi) {
    return lo + (hi - lo) * static_cast<double>(rng() >> 11) * (1.0 / 9007199254740992.0);
  };
  std::vector<CurvaturePiece> p;
  double total = 0.0, k = 0.0;
  while (total < length) {
    const double next_k = uniform(-1.0 / 30.0, 1.0 / 30.0);
    const double transition = uniform(20.0, 60.0);
    const double hold = uniform(10.0, 80.0);
    p.push_back({transition, k, next_k});
    p.push_back({hold, next_k, next_k});
    total += transition + hold;
    k = next_k;
  }
  return p;
}

}  // namespace ft
