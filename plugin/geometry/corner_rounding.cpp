#include "plugin/geometry/corner_rounding.h"

#include <algorithm>
#include <cmath>

namespace ft {
namespace {

constexpr double kInvSqrt2Pi = 0.3989422804014327;
constexpr double kReach = 3.0;        // a kink's Gaussian is cut at 3 sigma: E(3 sigma) = 4e-4 sigma
constexpr double kMinSigma = 0.02;    // m: narrower is left as a kink (the spline fit takes it)
constexpr double kCheckStep = 2.0;    // m between the points the corridor is checked at
constexpr double kMinSpeed = 0.5;     // |r~'| below this would fold the line (tangents mixed across a hairpin)
constexpr int kRounds = 60;
// Neighbouring kinks spread very differently would make a bump of curvature where the narrow one sits:
// widths change by at most this per metre along the line.
constexpr double kSigmaSlope = 0.25;

struct Kink {
  double u = 0.0;
  Eigen::Vector2d dt = Eigen::Vector2d::Zero();
  double sigma = 0.0;
  double cap = 0.0;
  size_t vertex = 0;
};

// The polyline as a function of chord length u, with its kinks.
class Polyline {
 public:
  Polyline(const std::vector<Eigen::Vector2d>& pts, bool closed) : pts_(pts), closed_(closed) {
    const size_t n = pts.size();
    const size_t nseg = closed ? n : n - 1;
    u_.assign(nseg + 1, 0.0);
    for (size_t k = 0; k < nseg; ++k) {
      const Eigen::Vector2d d = pts[(k + 1) % n] - pts[k];
      u_[k + 1] = u_[k] + d.norm();
      t_.push_back(d.normalized());
    }
  }
  double length() const { return u_.back(); }
  size_t segments() const { return t_.size(); }
  double u(size_t k) const { return u_[k]; }
  const Eigen::Vector2d& tangent(size_t k) const { return t_[k]; }
  bool closed() const { return closed_; }
  // Point at chord length u on segment k.
  Eigen::Vector2d At(size_t k, double u) const { return pts_[k] + (u - u_[k]) * t_[k]; }

 private:
  const std::vector<Eigen::Vector2d>& pts_;
  bool closed_;
  std::vector<double> u_;
  std::vector<Eigen::Vector2d> t_;
};

std::vector<Kink> Kinks(const Polyline& line, const std::vector<double>& corridor, double max_sigma) {
  const size_t nseg = line.segments();
  const size_t n = line.closed() ? nseg : nseg + 1;
  const double length = line.length();
  std::vector<Kink> kinks;
  for (size_t i = line.closed() ? 0 : 1; i < (line.closed() ? n : n - 1); ++i) {
    Kink k;
    k.vertex = i;
    k.u = line.u(i);
    k.dt = line.tangent(i % nseg) - line.tangent((i + nseg - 1) % nseg);
    k.cap = line.closed() ? std::min(max_sigma, length / 8.0) : std::min({max_sigma, 0.5 * k.u, 0.5 * (length - k.u)});
    const double cut = kInvSqrt2Pi * k.dt.norm();  // the cut at the vertex per metre of sigma
    k.sigma = std::min(k.cap, cut > 0 ? std::max(0.0, corridor[i]) / cut : k.cap);
    if (k.dt.norm() > 1e-12) kinks.push_back(k);
  }
  return kinks;
}

// Lowers widths so that sigma_i <= sigma_j + kSigmaSlope |u_i - u_j| (two sweeps over the sorted kinks).
void LimitSlope(std::vector<Kink>* kinks) {
  std::vector<Kink>& k = *kinks;
  for (size_t j = 1; j < k.size(); ++j) k[j].sigma = std::min(k[j].sigma, k[j - 1].sigma + kSigmaSlope * (k[j].u - k[j - 1].u));
  for (size_t j = k.size(); j-- > 1;) k[j - 1].sigma = std::min(k[j - 1].sigma, k[j].sigma + kSigmaSlope * (k[j].u - k[j - 1].u));
}

// E(x) and E'(x) + H(x) = Phi(x / sigma) for one kink.
double Spread(double x, double sigma) {
  const double z = std::abs(x) / sigma;
  return sigma * kInvSqrt2Pi * std::exp(-0.5 * z * z) - std::abs(x) * 0.5 * std::erfc(z / std::sqrt(2.0));
}
double Cdf(double x, double sigma) { return 0.5 * std::erfc(-x / (sigma * std::sqrt(2.0))); }

// Points of chord length, each with its segment: every vertex, and every kCheckStep (or `step`) between.
struct Probe {
  double u;
  size_t seg;
};

std::vector<Probe> Probes(const Polyline& line, double step) {
  std::vector<Probe> out;
  for (size_t k = 0; k < line.segments(); ++k) {
    const double len = line.u(k + 1) - line.u(k);
    const int pieces = std::max(1, static_cast<int>(std::ceil(len / step)));
    for (int j = 0; j < pieces; ++j) out.push_back({line.u(k) + len * j / pieces, k});
  }
  if (!line.closed()) out.push_back({line.length(), line.segments() - 1});
  return out;
}

// The rounded line's offset from the polyline and its derivative's defect at each probe, summed over the
// kinks that reach it (periodic images on a closed line).
void Evaluate(const Polyline& line, const std::vector<Kink>& kinks, const std::vector<Probe>& probes,
              std::vector<Eigen::Vector2d>* offset, std::vector<Eigen::Vector2d>* tangent,
              std::vector<std::vector<int>>* reach) {
  offset->assign(probes.size(), Eigen::Vector2d::Zero());
  tangent->resize(probes.size());
  for (size_t p = 0; p < probes.size(); ++p) (*tangent)[p] = line.tangent(probes[p].seg);
  if (reach != nullptr) reach->assign(probes.size(), {});
  const double length = line.length();
  for (size_t j = 0; j < kinks.size(); ++j) {
    const Kink& k = kinks[j];
    if (k.sigma < kMinSigma) continue;
    for (int image = line.closed() ? -1 : 0; image <= (line.closed() ? 1 : 0); ++image) {
      const double centre = k.u + image * length;
      const double lo = centre - kReach * k.sigma, hi = centre + kReach * k.sigma;
      auto it = std::lower_bound(probes.begin(), probes.end(), lo, [](const Probe& p, double v) { return p.u < v; });
      for (; it != probes.end() && it->u <= hi; ++it) {
        const size_t p = static_cast<size_t>(it - probes.begin());
        const double x = it->u - centre;
        (*offset)[p] += Spread(x, k.sigma) * k.dt;
        (*tangent)[p] += (Cdf(x, k.sigma) - (x >= 0 ? 1.0 : 0.0)) * k.dt;
        if (reach != nullptr) (*reach)[p].push_back(static_cast<int>(j));
      }
    }
  }
}

}  // namespace

RoundedPolyline RoundCorners(const std::vector<Eigen::Vector2d>& points, bool closed,
                             const std::vector<double>& corridor, double max_sigma, double spacing) {
  const Polyline line(points, closed);
  const size_t n = points.size();
  std::vector<Kink> kinks = Kinks(line, corridor, max_sigma);
  const std::vector<Probe> probes = Probes(line, kCheckStep);
  const auto bound = [&](size_t seg) { return std::max(0.0, std::min(corridor[seg], corridor[(seg + 1) % n])); };

  std::vector<Eigen::Vector2d> offset, tangent;
  std::vector<std::vector<int>> reach;
  LimitSlope(&kinks);
  for (int round = 0; round < kRounds; ++round) {
    Evaluate(line, kinks, probes, &offset, &tangent, &reach);
    std::vector<double> factor(kinks.size(), 1.0);
    bool any = false;
    for (size_t p = 0; p < probes.size(); ++p) {
      const double dev = offset[p].norm(), b = bound(probes[p].seg);
      double f = 1.0;
      if (dev > b) f = std::clamp(b / dev, 0.5, 0.9);
      if (tangent[p].norm() < kMinSpeed) f = std::min(f, 0.8);
      if (f == 1.0) continue;
      any = true;
      for (const int j : reach[p]) factor[static_cast<size_t>(j)] = std::min(factor[static_cast<size_t>(j)], f);
    }
    if (!any) break;
    for (size_t j = 0; j < kinks.size(); ++j) kinks[j].sigma *= factor[j];
    LimitSlope(&kinks);
    if (round + 1 == kRounds) {
      for (size_t j = 0; j < kinks.size(); ++j) {
        if (factor[j] < 1.0) kinks[j].sigma = 0.0;  // still out: leave these kinks to the spline
      }
    }
  }

  RoundedPolyline out;
  out.sigma.assign(n, 0.0);
  for (const Kink& k : kinks) out.sigma[k.vertex] = k.sigma < kMinSigma ? 0.0 : k.sigma;
  const std::vector<Probe> samples = Probes(line, spacing);
  Evaluate(line, kinks, samples, &offset, &tangent, nullptr);
  for (size_t p = 0; p < samples.size(); ++p) {
    out.points.push_back(line.At(samples[p].seg, samples[p].u) + offset[p]);
    out.vertex.push_back(samples[p].seg);
    out.max_deviation = std::max(out.max_deviation, offset[p].norm());
  }
  return out;
}

}  // namespace ft
