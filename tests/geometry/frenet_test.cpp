// Cartesian <-> Frenet: round trips on many curves, the exact formulas against finite differences of
// simulated motion, and the paper's Eq. 1 errors that the exact formulas avoid.
#include "plugin/geometry/frenet.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "common/math.h"
#include "plugin/geometry/curves.h"
#include "plugin/geometry/path_matcher.h"

namespace ft {
namespace {


struct NamedLine {
  std::string name;
  ReferenceLine line;
};

std::vector<NamedLine> Curves() {
  std::vector<NamedLine> out;
  const auto add = [&](const std::string& name, const std::vector<CurvaturePiece>& profile, double spacing) {
    out.push_back({name, ReferenceLine::FromPolyline(Points(IntegrateProfile(profile, spacing)))});
  };
  add("line", {{200.0, 0.0, 0.0}}, 5.0);
  add("arc_left_R20", {{80.0, 1.0 / 20, 1.0 / 20}}, 1.0);
  add("arc_right_R100", {{200.0, -1.0 / 100, -1.0 / 100}}, 2.0);
  add("clothoid", {{150.0, 0.0, 1.0 / 25}}, 1.0);
  add("s_curve", BuiltinProfile("clothoid_road"), 2.0);
  add("hairpin", BuiltinProfile("hairpin"), 0.5);
  add("tight_course", BuiltinProfile("tight_course"), 1.0);
  for (std::uint64_t seed = 1; seed <= 12; ++seed) add("random_" + std::to_string(seed), RandomRoad(400.0, seed), 2.0);
  return out;
}

// A random Frenet state that stays inside the conversion's domain on this line at s.
FrenetState RandomFrenet(const ReferenceLine& line, double s, std::mt19937_64& rng) {
  const ReferencePoint r = line.At(s);
  const double l_max = std::min(3.0, 0.5 / std::max(std::abs(r.kappa), 1e-3));
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  FrenetState f;
  f.s = s;
  f.l = l_max * U(rng);
  f.l_prime = 0.3 * U(rng);
  f.l_pprime = 0.05 * U(rng);
  f.s_dot = 5.0 + 20.0 * (0.5 + 0.5 * U(rng));
  f.s_ddot = 3.0 * U(rng);
  return f;
}

TEST(Frenet, RoundTripFrenetCartesianFrenet) {
  std::mt19937_64 rng(2024);
  for (const NamedLine& c : Curves()) {
    const PathMatcher matcher(c.line);
    std::uniform_real_distribution<double> S(1.0, c.line.length() - 1.0);
    for (int i = 0; i < 300; ++i) {
      const FrenetState f = RandomFrenet(c.line, S(rng), rng);
      const CartesianState x = ToCartesian(c.line.At(f.s), f);
      const MatchResult m = matcher.Match({x.x, x.y}, x.theta, f.s + 0.7);
      const FrenetState g = ToFrenet(m.ref, x);
      ASSERT_NEAR(g.s, f.s, 1e-6) << c.name << " #" << i;
      ASSERT_NEAR(g.l, f.l, 1e-6) << c.name;
      ASSERT_NEAR(g.l_prime, f.l_prime, 1e-6) << c.name;
      ASSERT_NEAR(g.l_pprime, f.l_pprime, 1e-6) << c.name;
      ASSERT_NEAR(g.s_dot, f.s_dot, 1e-6) << c.name;
      ASSERT_NEAR(g.s_ddot, f.s_ddot, 1e-6) << c.name;
    }
  }
}

TEST(Frenet, RoundTripCartesianFrenetCartesian) {
  std::mt19937_64 rng(77);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  for (const NamedLine& c : Curves()) {
    const PathMatcher matcher(c.line);
    std::uniform_real_distribution<double> S(1.0, c.line.length() - 1.0);
    for (int i = 0; i < 300; ++i) {
      const double s = S(rng);
      const ReferencePoint r = c.line.At(s);
      const double l = std::min(3.0, 0.5 / std::max(std::abs(r.kappa), 1e-3)) * U(rng);
      CartesianState x;
      x.x = r.x - l * std::sin(r.theta);
      x.y = r.y + l * std::cos(r.theta);
      x.theta = r.theta + 0.4 * U(rng);
      x.v = 1.0 + 25.0 * (0.5 + 0.5 * U(rng));
      x.a = 4.0 * U(rng);
      x.kappa = 0.1 * U(rng);
      const MatchResult m = matcher.MatchGlobal({x.x, x.y}, x.theta);
      const CartesianState y = ToCartesian(m.ref, ToFrenet(m.ref, x));
      ASSERT_NEAR(y.x, x.x, 1e-6) << c.name << " #" << i;
      ASSERT_NEAR(y.y, x.y, 1e-6) << c.name;
      ASSERT_NEAR(WrapAngle(y.theta - x.theta), 0.0, 1e-6) << c.name;
      ASSERT_NEAR(y.v, x.v, 1e-6) << c.name;
      ASSERT_NEAR(y.a, x.a, 1e-6) << c.name;
      ASSERT_NEAR(y.kappa, x.kappa, 1e-6) << c.name;
    }
  }
}

// A vehicle weaving around a reference: Cartesian trajectory known analytically in time.
struct Motion {
  const ReferenceLine* line;
  // Built in Frenet terms for convenience: s(t), l(t), mapped to Cartesian exactly through the line.
  double S(double t) const { return 10.0 + 12.0 * t + 0.4 * t * t; }
  double L(double t) const { return 1.2 * std::sin(0.9 * t) + 0.3 * std::cos(2.1 * t); }
  Eigen::Vector2d P(double t) const {
    const ReferencePoint r = line->At(S(t));
    return {r.x - L(t) * std::sin(r.theta), r.y + L(t) * std::cos(r.theta)};
  }
  CartesianState State(double t) const {
    const double e = 1e-4;  // the Cartesian state from the position by high-order differences
    const Eigen::Vector2d pm2 = P(t - 2 * e), pm = P(t - e), p = P(t), pp = P(t + e), pp2 = P(t + 2 * e);
    const Eigen::Vector2d vel = (pm2 - 8.0 * pm + 8.0 * pp - pp2) / (12.0 * e);
    const Eigen::Vector2d acc = (-pm2 + 16.0 * pm - 30.0 * p + 16.0 * pp - pp2) / (12.0 * e * e);
    CartesianState c;
    c.x = p.x();
    c.y = p.y();
    c.v = vel.norm();
    c.theta = std::atan2(vel.y(), vel.x());
    c.a = vel.dot(acc) / c.v;
    c.kappa = (vel.x() * acc.y() - vel.y() * acc.x()) / (c.v * c.v * c.v);
    return c;
  }
};

TEST(Frenet, ExactDerivativesMatchFiniteDifferencesAlongMotion) {
  const ReferenceLine line = ReferenceLine::FromPolyline(Points(IntegrateProfile(BuiltinProfile("clothoid_road"), 1.0)));
  const PathMatcher matcher(line);
  const Motion motion{&line};
  const auto frenet = [&](double t) {
    const CartesianState c = motion.State(t);
    return ToFrenet(matcher.MatchGlobal({c.x, c.y}, c.theta).ref, c);
  };
  const double h = 1e-3;
  for (double t = 0.5; t < 20.0; t += 0.37) {
    const FrenetState m = frenet(t - h), f = frenet(t), p = frenet(t + h);
    EXPECT_NEAR(f.s, motion.S(t), 1e-6);
    EXPECT_NEAR(f.l, motion.L(t), 1e-6);
    EXPECT_NEAR((p.s - m.s) / (2 * h), f.s_dot, 1e-4) << t;
    EXPECT_NEAR((p.s - 2 * f.s + m.s) / (h * h), f.s_ddot, 2e-2) << t;
    EXPECT_NEAR((p.l - m.l) / (2 * h), f.l_dot, 1e-4) << t;
    EXPECT_NEAR((p.l - 2 * f.l + m.l) / (h * h), f.l_ddot, 2e-2) << t;
    EXPECT_NEAR((p.l - m.l) / (p.s - m.s), f.l_prime, 1e-5) << t;
    EXPECT_NEAR((p.l_prime - m.l_prime) / (p.s - m.s), f.l_pprime, 1e-3) << t;
  }
}

TEST(Frenet, PaperEquationOneErrorsAreAvoided) {
  // Driving straight at constant speed across an R = 50 m curve with a 7 deg heading error.
  const ReferenceLine line = ReferenceLine::FromPolyline(Points(IntegrateProfile({{200.0, 1.0 / 50, 1.0 / 50}}, 1.0)));
  const ReferencePoint r = line.At(100.0);
  CartesianState c;
  c.x = r.x;
  c.y = r.y;
  c.theta = r.theta + 7.0 * kPi / 180.0;
  c.v = 15.0;
  c.a = 0.0;
  c.kappa = 0.0;
  const FrenetState f = ToFrenet(r, c);
  EXPECT_NEAR(f.s_dot, c.v * std::cos(7.0 * kPi / 180.0), 1e-9);  // not v / cos(dtheta): 1.5% apart here
  EXPECT_GT(std::abs(c.v / std::cos(f.dtheta) - f.s_dot) / f.s_dot, 0.01);
  EXPECT_NEAR(f.l_dot, c.v * std::sin(f.dtheta), 1e-12);
  // The paper's l_ddot = a sin(dtheta) is zero here; the exact one has the curvature term
  // v cos(dtheta) (v kappa - kappa_r s_dot), -4.4 m/s^2 here.
  EXPECT_EQ(c.a * std::sin(f.dtheta), 0.0);
  EXPECT_NEAR(f.l_ddot, c.v * std::cos(f.dtheta) * (c.v * c.kappa - r.kappa * f.s_dot), 1e-9);
  EXPECT_LT(f.l_ddot, -4.0);
}

TEST(Frenet, WrapAngleRange) {
  EXPECT_NEAR(WrapAngle(3 * kPi), kPi, 1e-12);
  EXPECT_NEAR(WrapAngle(-3 * kPi), kPi, 1e-12);
  EXPECT_NEAR(WrapAngle(0.5), 0.5, 1e-15);
  EXPECT_NEAR(WrapAngle(-kPi + 1e-9), -kPi + 1e-9, 1e-12);
  EXPECT_NEAR(WrapAngle(2 * kPi + 0.1), 0.1, 1e-12);
}

}  // namespace
}  // namespace ft
