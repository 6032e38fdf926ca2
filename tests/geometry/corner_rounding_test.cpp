// Corner rounding (Options::corridor): an import's kinks become the widest curves the corridor allows,
// with curvature of one sign per kink and bounded change, and a straight digitised with jitter stays straight.
#include "plugin/geometry/corner_rounding.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "common/math.h"
#include "plugin/geometry/reference_line.h"

namespace ft {
namespace {

// Two straight legs of `leg` m meeting at the origin, the second turned by `angle` rad (> 0 left).
std::vector<Eigen::Vector2d> Kink(double angle, double leg) {
  return {Eigen::Vector2d(-leg, 0.0), Eigen::Vector2d(0.0, 0.0), leg * Eigen::Vector2d(std::cos(angle), std::sin(angle))};
}

ReferenceLine Rounded(const std::vector<Eigen::Vector2d>& pts, double corridor) {
  ReferenceLine::Options o;
  o.closure = ReferenceLine::Closure::kOpen;
  o.fit_target = 0.002;  // as for a route: the spline follows the rounded line
  o.corridor.assign(pts.size(), corridor - o.fit_target);
  return ReferenceLine::FromPolyline(pts, o);
}

double DistanceToPolyline(const Eigen::Vector2d& p, const std::vector<Eigen::Vector2d>& poly) {
  double best = INFINITY;
  for (size_t i = 0; i + 1 < poly.size(); ++i) {
    const Eigen::Vector2d ab = poly[i + 1] - poly[i];
    const double w = std::clamp((p - poly[i]).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
    best = std::min(best, (p - poly[i] - w * ab).norm());
  }
  return best;
}

struct Profile {
  double kappa_min = INFINITY, kappa_max = -INFINITY, dkappa_max = 0.0, deviation_max = 0.0;
};

Profile Measure(const ReferenceLine& line, const std::vector<Eigen::Vector2d>& poly) {
  Profile p;
  for (double s = 0.0; s <= line.length(); s += 0.05) {
    const ReferencePoint r = line.At(s);
    p.kappa_min = std::min(p.kappa_min, r.kappa);
    p.kappa_max = std::max(p.kappa_max, r.kappa);
    p.dkappa_max = std::max(p.dkappa_max, std::abs(r.dkappa));
    p.deviation_max = std::max(p.deviation_max, DistanceToPolyline({r.x, r.y}, poly));
  }
  return p;
}

TEST(CornerRounding, AKinkBecomesAWideTurnOfOneSignWithinTheCorridor) {
  for (const double deg : {2.0, 10.0, 30.0, -10.0}) {
    const double a = deg * kPi / 180.0;
    const auto poly = Kink(a, 200.0);
    const Profile p = Measure(Rounded(poly, 0.3), poly);
    // The widest arc tangent to both legs within 0.3 m of the vertex has R = 0.3 / (1 / cos(a / 2) - 1).
    const double widest = 0.3 / (1.0 / std::cos(a / 2.0) - 1.0);
    const double peak = a > 0 ? p.kappa_max : -p.kappa_min;
    const double opposite = a > 0 ? -p.kappa_min : p.kappa_max;
    EXPECT_LT(opposite, 1e-3 * peak) << deg << " deg: curvature of the other sign";
    EXPECT_LT(peak, 1.5 / widest) << deg << " deg";  // nearly the widest arc (a Gaussian, not an arc)
    EXPECT_LE(p.deviation_max, 0.3 + 1e-3) << deg << " deg";
    EXPECT_GT(p.deviation_max, 0.2) << deg << " deg: the corridor is left unused";
    // Unrounded, the same kink is followed within the fit's 2 cm: far sharper.
    ReferenceLine::Options raw;
    raw.fit_target = 0.02;
    const Profile q = Measure(ReferenceLine::FromPolyline(poly, raw), poly);
    EXPECT_GT(std::max(q.kappa_max, -q.kappa_min), 2.0 * peak) << deg << " deg";
  }
}

TEST(CornerRounding, AJitteredStraightBecomesStraight) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> jitter(-0.04, 0.04);
  std::vector<Eigen::Vector2d> poly;
  for (int i = 0; i <= 100; ++i) poly.emplace_back(8.0 * i, i == 0 || i == 100 ? 0.0 : jitter(rng));
  const Profile p = Measure(Rounded(poly, 0.3), poly);
  EXPECT_LT(std::max(p.kappa_max, -p.kappa_min), 5e-4);  // radius over 2 km
  EXPECT_LT(p.dkappa_max, 1e-4);
  EXPECT_LE(p.deviation_max, 0.3 + 1e-3);
  ReferenceLine::Options raw;
  raw.fit_target = 0.02;
  const Profile q = Measure(ReferenceLine::FromPolyline(poly, raw), poly);
  EXPECT_GT(q.dkappa_max, 5.0 * p.dkappa_max);  // followed, the jitter rings
}

TEST(CornerRounding, AnArcKeepsItsCurvatureAndTheCorridor) {
  // R = 40 m, a vertex every 4 m, between straights: the rounding may pull inwards by at most the corridor.
  std::vector<Eigen::Vector2d> poly{Eigen::Vector2d(-100.0, -40.0)};
  for (int i = 0; i <= 15; ++i) {
    const double t = -kPi / 2 + i * 0.1;
    poly.emplace_back(40.0 * std::cos(t), 40.0 * std::sin(t));
  }
  const Eigen::Vector2d exit(-std::sin(-kPi / 2 + 1.5), std::cos(-kPi / 2 + 1.5));
  poly.push_back(poly.back() + 100.0 * exit);
  const RoundedPolyline r = RoundCorners(poly, false, std::vector<double>(poly.size(), 0.3));
  EXPECT_LE(r.max_deviation, 0.3 + 1e-9);
  const Profile p = Measure(Rounded(poly, 0.3), poly);
  EXPECT_NEAR(p.kappa_max, 1.0 / 40.0, 0.1 / 40.0);
  EXPECT_GT(p.kappa_min, -1e-4);
}

TEST(CornerRounding, AZeroCorridorLeavesThePolylineAlone) {
  const auto poly = Kink(0.5, 50.0);
  const RoundedPolyline r = RoundCorners(poly, false, std::vector<double>(poly.size(), 0.0));
  EXPECT_EQ(r.max_deviation, 0.0);
  for (const double s : r.sigma) EXPECT_EQ(s, 0.0);
}

TEST(CornerRounding, TheCorridorMustBeGivenPerPoint) {
  ReferenceLine::Options o;
  o.corridor = {0.3};
  EXPECT_THROW(ReferenceLine::FromPolyline(Kink(0.2, 50.0), o), InputError);
}

}  // namespace
}  // namespace ft
