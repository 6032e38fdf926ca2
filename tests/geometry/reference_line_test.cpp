// Reference lines from polylines: smoothness, accuracy against the exact curves, closed loops, bad input.
#include "plugin/geometry/reference_line.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "common/errors.h"
#include "common/math.h"
#include "plugin/geometry/curves.h"

namespace ft {
namespace {


double DistanceToPolyline(const Eigen::Vector2d& p, const std::vector<Eigen::Vector2d>& poly, bool closed) {
  double best = INFINITY;
  const size_t n = closed ? poly.size() : poly.size() - 1;
  for (size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d& a = poly[i];
    const Eigen::Vector2d ab = poly[(i + 1) % poly.size()] - a;
    const double w = ab.squaredNorm() > 0 ? std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0) : 0.0;
    best = std::min(best, (p - a - w * ab).norm());
  }
  return best;
}

// Max distance both ways between the line (sampled every 5 cm) and the polyline; `slack` is allowed extra
// for the line's distance from the chords (their sagitta on sparse curves).
double Deviation(const ReferenceLine& line, const std::vector<Eigen::Vector2d>& poly, bool closed,
                 double slack = 0.0) {
  std::vector<Eigen::Vector2d> dense;
  for (double s = 0; s <= line.length(); s += 0.05) {
    const ReferencePoint r = line.At(s);
    dense.emplace_back(r.x, r.y);
  }
  double dev = 0.0;
  for (const auto& p : dense) dev = std::max(dev, DistanceToPolyline(p, poly, closed) - slack);
  for (const auto& p : poly) dev = std::max(dev, DistanceToPolyline(p, dense, closed));
  return dev;
}

std::vector<Eigen::Vector2d> Circle(double radius, int points, bool close_it) {
  std::vector<Eigen::Vector2d> out;
  for (int i = 0; i < points; ++i) {
    const double a = 2 * kPi * i / points;
    out.emplace_back(radius * std::cos(a), radius * std::sin(a));
  }
  if (close_it) out.push_back(out.front());
  return out;
}

TEST(ReferenceLine, CurvatureOfSampledCircleWithinHalfPercent) {
  for (const double radius : {6.0, 25.0, 100.0, 500.0}) {
    // Chord spacing about 2 m (SUMO-like), at least 48 points round (sagitta 1.3 cm at R = 6 m).
    const int points = std::max(48, static_cast<int>(2 * kPi * radius / 2.0));
    const ReferenceLine line = ReferenceLine::FromPolyline(Circle(radius, points, true));
    ASSERT_TRUE(line.closed());
    EXPECT_NEAR(line.length(), 2 * kPi * radius, 2 * kPi * radius * 0.005);
    for (int i = 0; i < 500; ++i) {
      const double s = line.length() * i / 500.0;
      EXPECT_NEAR(line.At(s).kappa, 1.0 / radius, 0.005 / radius) << "R=" << radius << " s=" << s;
    }
  }
}

TEST(ReferenceLine, SignConventions) {
  // Counter-clockwise circle: kappa > 0, heading = position angle + 90 deg.
  const ReferenceLine ccw = ReferenceLine::FromPolyline(Circle(20.0, 90, true));
  const ReferencePoint p = ccw.At(0.0);
  EXPECT_GT(p.kappa, 0.0);
  const double expected_theta = std::atan2(p.y, p.x) + kPi / 2;
  EXPECT_NEAR(std::remainder(p.theta - expected_theta, 2 * kPi), 0.0, 1e-3);
  // A line along +x has heading 0, zero curvature; reversed it has heading pi.
  const ReferenceLine east = ReferenceLine::FromPolyline({{0, 0}, {10, 0}, {20, 0}});
  EXPECT_NEAR(east.At(7.0).theta, 0.0, 1e-12);
  EXPECT_NEAR(east.At(7.0).kappa, 0.0, 1e-12);
  EXPECT_NEAR(east.At(7.0).x, 7.0, 1e-9);
  const ReferenceLine west = ReferenceLine::FromPolyline({{20, 0}, {0, 0}});
  EXPECT_NEAR(std::abs(west.At(3.0).theta), kPi, 1e-12);
  EXPECT_NEAR(west.length(), 20.0, 1e-9);
}

TEST(ReferenceLine, FollowsBuiltinCurvesWithinTolerance) {
  for (const std::string& name : BuiltinProfileNames()) {
    const auto samples = IntegrateProfile(BuiltinProfile(name), 2.0);
    const auto poly = Points(samples);
    const ReferenceLine line = ReferenceLine::FromPolyline(poly);
    EXPECT_LE(Deviation(line, poly, false), 0.1) << name;
    EXPECT_NEAR(line.length(), samples.back().s, 0.002 * samples.back().s) << name;
    if (name == "hairpin") continue;  // its curvature steps from 0 to 1/6: checked in HairpinArcCurvature
    // Curvature close to the exact profile (polyline chords + smoothing blur clothoid corners a little).
    double worst = 0.0;
    for (const CurveSample& c : samples) {
      if (c.s < 5.0 || c.s > samples.back().s - 5.0) continue;
      worst = std::max(worst, std::abs(line.At(c.s * line.length() / samples.back().s).kappa - c.kappa));
    }
    EXPECT_LT(worst, 0.02) << name;  // 1/m; the tightest arc here has kappa 0.167
  }
}

TEST(ReferenceLine, HairpinArcCurvature) {
  const auto samples = IntegrateProfile(BuiltinProfile("hairpin"), 0.5);
  const ReferenceLine line = ReferenceLine::FromPolyline(Points(samples));
  // The R = 6 m half circle runs from s = 60 to 60 + 6 pi; 4 m away from the curvature steps it is 1/6.
  for (double s = 64.0; s < 60.0 + 6.0 * kPi - 4.0; s += 0.25) {
    EXPECT_NEAR(line.At(s).kappa, 1.0 / 6.0, 0.02 / 6.0) << s;  // 2%: the steps ring into the arc
  }
  for (double s = 5.0; s < 55.0; s += 0.5) EXPECT_NEAR(line.At(s).kappa, 0.0, 1e-3) << s;
}

TEST(ReferenceLine, HeadingAndCurvatureContinuousAcrossSpans) {
  const ReferenceLine line = ReferenceLine::FromPolyline(Points(IntegrateProfile(BuiltinProfile("tight_course"), 1.5)));
  const double h = line.span_length();
  for (int k = 1; k < line.span_count(); ++k) {
    const ReferencePoint a = line.At(k * h - 1e-9), b = line.At(k * h + 1e-9);
    ASSERT_NEAR(a.x, b.x, 1e-8);
    ASSERT_NEAR(a.y, b.y, 1e-8);
    ASSERT_NEAR(std::remainder(a.theta - b.theta, 2 * kPi), 0.0, 1e-8) << k;
    ASSERT_NEAR(a.kappa, b.kappa, 1e-6) << k;
  }
}

TEST(ReferenceLine, ParameterIsArcLength) {
  const ReferenceLine line = ReferenceLine::FromPolyline(Points(IntegrateProfile(BuiltinProfile("hairpin"), 1.0)));
  for (double s = 0.0; s < line.length(); s += 0.137) {
    Eigen::Vector2d d1;
    line.Eval(s, nullptr, &d1, nullptr, nullptr);
    ASSERT_NEAR(d1.norm(), 1.0, 1e-6) << s;
  }
}

TEST(ReferenceLine, DerivativesMatchFiniteDifferences) {
  const ReferenceLine line = ReferenceLine::FromPolyline(Points(IntegrateProfile(RandomRoad(600.0, 3), 2.0)));
  const double e = 1e-4;
  for (double s = 5.0; s < line.length() - 5.0; s += 3.1) {
    const ReferencePoint m = line.At(s - e), c = line.At(s), p = line.At(s + e);
    EXPECT_NEAR(std::remainder(p.theta - m.theta, 2 * kPi) / (2 * e), c.kappa, 1e-6) << s;
    EXPECT_NEAR((p.kappa - m.kappa) / (2 * e), c.dkappa, 1e-5) << s;
    EXPECT_NEAR((p.x - m.x) / (2 * e), std::cos(c.theta), 1e-6) << s;
  }
}

TEST(ReferenceLine, ClosedLoopWrapsS) {
  const ReferenceLine line = ReferenceLine::FromPolyline(Circle(30.0, 60, true));
  const double L = line.length();
  for (const double s : {0.0, 1.0, 17.3, L - 0.5}) {
    const ReferencePoint a = line.At(s), b = line.At(s + L), c = line.At(s - 2 * L);
    EXPECT_NEAR(a.x, b.x, 1e-9);
    EXPECT_NEAR(a.y, c.y, 1e-9);
    EXPECT_NEAR(b.s, line.Wrap(s), 1e-9);
  }
  // Smooth across the seam.
  const ReferencePoint before = line.At(L - 1e-7), after = line.At(1e-7);
  EXPECT_NEAR(before.x, after.x, 1e-6);
  EXPECT_NEAR(before.kappa, after.kappa, 1e-5);
  EXPECT_NEAR(line.Delta(L - 1.0, 1.0), 2.0, 1e-12);
  // Forcing the loop open gives ends that do not wrap.
  ReferenceLine::Options open;
  open.closure = ReferenceLine::Closure::kOpen;
  EXPECT_FALSE(ReferenceLine::FromPolyline(Circle(30.0, 60, true), open).closed());
  // A closed ring given without a repeated point, closure forced.
  ReferenceLine::Options closed;
  closed.closure = ReferenceLine::Closure::kClosed;
  EXPECT_TRUE(ReferenceLine::FromPolyline(Circle(30.0, 60, false), closed).closed());
}

TEST(ReferenceLine, OpenEndsExtendStraight) {
  const ReferenceLine line = ReferenceLine::FromPolyline(Circle(30.0, 60, false));  // open 354-degree arc
  const ReferencePoint end = line.At(line.length()), beyond = line.At(line.length() + 2.0);
  EXPECT_NEAR(beyond.x, end.x + 2.0 * std::cos(end.theta), 1e-9);
  EXPECT_NEAR(beyond.y, end.y + 2.0 * std::sin(end.theta), 1e-9);
  EXPECT_EQ(beyond.kappa, 0.0);
  const ReferencePoint start = line.At(0.0), before = line.At(-1.0);
  EXPECT_NEAR(before.x, start.x - std::cos(start.theta), 1e-9);
}

TEST(ReferenceLine, MessyPolylinesStayClose) {
  std::mt19937_64 rng(11);
  std::normal_distribution<double> jitter(0.0, 1e-4);
  // Dense (every 2 cm), sparse (every 15 m on R = 200), duplicated and near-duplicated points, tiny segments.
  std::vector<std::vector<Eigen::Vector2d>> cases;
  cases.push_back(Points(IntegrateProfile(BuiltinProfile("tight_course"), 0.02)));
  cases.push_back(Points(IntegrateProfile({{300.0, 1.0 / 200, 1.0 / 200}}, 15.0)));
  auto dup = Points(IntegrateProfile(BuiltinProfile("tight_course"), 1.0));
  std::vector<Eigen::Vector2d> messy;
  for (size_t i = 0; i < dup.size(); ++i) {
    messy.push_back(dup[i]);
    if (i % 3 == 0) messy.push_back(dup[i]);                                                 // duplicate
    if (i % 5 == 0) messy.push_back(dup[i] + Eigen::Vector2d(jitter(rng), jitter(rng)));     // near-duplicate
    if (i % 7 == 0 && i + 1 < dup.size()) messy.push_back(dup[i] + 0.01 * (dup[i + 1] - dup[i]));  // 1 cm segment
  }
  cases.push_back(messy);
  cases.push_back({{0, 0}, {100, 0}});  // two points, 100 m apart
  const double sagitta[] = {0.0, 15.0 * 15.0 / (8 * 200.0), 0.0, 0.0};
  for (size_t c = 0; c < cases.size(); ++c) {
    const ReferenceLine line = ReferenceLine::FromPolyline(cases[c]);
    EXPECT_LE(Deviation(line, cases[c], false, sagitta[c]), 0.1) << "case " << c;
    for (double s = 0; s < line.length(); s += 0.25) {
      const ReferencePoint r = line.At(s);
      ASSERT_TRUE(std::isfinite(r.x) && std::isfinite(r.theta) && std::isfinite(r.kappa) && std::isfinite(r.dkappa))
          << "case " << c << " s=" << s;
    }
  }
}

TEST(ReferenceLine, SumoStyleKinksAreSmoothed) {
  // A lane shape: straight, then a 4-point internal junction lane turning 90 deg at R ~ 10 m, then straight.
  std::vector<Eigen::Vector2d> poly{{0, 0}, {50, 0}, {53.8, 0.8}, {57.1, 2.9}, {59.2, 6.2}, {60, 10}, {60, 60}};
  const ReferenceLine line = ReferenceLine::FromPolyline(poly);
  EXPECT_LE(Deviation(line, poly, false), 0.1);
  double max_jump = 0.0;
  for (double s = 0.01; s < line.length(); s += 0.01) {
    max_jump = std::max(max_jump, std::abs(line.At(s).kappa - line.At(s - 0.01).kappa));
  }
  EXPECT_LT(max_jump, 0.01);  // curvature changes by < 0.01 1/m per cm: continuous, no spikes at vertices
}

void ExpectInputError(const std::vector<Eigen::Vector2d>& poly, const std::string& needle) {
  try {
    ReferenceLine::FromPolyline(poly);
    FAIL() << "accepted: " << needle;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
  }
}

TEST(ReferenceLine, DegenerateInputIsClearError) {
  ExpectInputError({}, "expected at least 2 distinct points, got 0");
  ExpectInputError({{1, 1}}, "expected at least 2 distinct points, got 1");
  ExpectInputError({{1, 1}, {1, 1}, {1, 1.0000001}}, "expected at least 2 distinct points, got 1 (of 3 given)");
  ExpectInputError({{0, 0}, {NAN, 1}, {2, 2}}, "point 1 is not finite");
  ExpectInputError({{0, 0}, {INFINITY, 1}}, "point 1 is not finite");
  ExpectInputError({{0, 0}, {0.004, 0}}, "at least 1 cm long");
  ExpectInputError({{0, 0}, {10, 0}, {0, 0.5}, {10, 0.5}}, "turns back on itself at point 1");  // reversals
  ExpectInputError({{0, 0}, {10, 0}, {10.001, 0.000}, {0, 0.3}}, "turns back on itself");
}

}  // namespace
}  // namespace ft
