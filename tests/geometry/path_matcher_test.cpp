// Matching points to a reference line: exact foot points, warm starts, hairpins, lost hints, wrap-around.
#include "plugin/geometry/path_matcher.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "common/math.h"
#include "plugin/geometry/curves.h"

namespace ft {
namespace {


ReferenceLine Line(const std::string& name, double spacing = 1.0) {
  return ReferenceLine::FromPolyline(Points(IntegrateProfile(BuiltinProfile(name), spacing)));
}

Eigen::Vector2d Offset(const ReferenceLine& line, double s, double l) {
  const ReferencePoint r = line.At(s);
  return {r.x - l * std::sin(r.theta), r.y + l * std::cos(r.theta)};
}

TEST(PathMatcher, FindsTheFootPointExactly) {
  const ReferenceLine line = Line("clothoid_road");
  const PathMatcher matcher(line);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> S(0.0, line.length()), L(-4.0, 4.0);
  for (int i = 0; i < 2000; ++i) {
    const double s = S(rng), l = L(rng);
    const MatchResult cold = matcher.MatchGlobal(Offset(line, s, l), line.At(s).theta);
    ASSERT_NEAR(cold.ref.s, s, 1e-7) << i;
    ASSERT_NEAR(cold.l, l, 1e-7) << i;
    const MatchResult warm = matcher.Match(Offset(line, s, l), line.At(s).theta, s + 1.5);
    ASSERT_TRUE(warm.warm);
    ASSERT_NEAR(warm.ref.s, s, 1e-7) << i;
  }
}

TEST(PathMatcher, LeftOfTheLineIsPositive) {
  const ReferenceLine line = ReferenceLine::FromPolyline({{0, 0}, {100, 0}});
  const PathMatcher matcher(line);
  EXPECT_NEAR(matcher.MatchGlobal({30, 2}, NAN).l, 2.0, 1e-12);
  EXPECT_NEAR(matcher.MatchGlobal({30, -1.5}, NAN).l, -1.5, 1e-12);
  EXPECT_NEAR(matcher.MatchGlobal({30, 2}, NAN).ref.s, 30.0, 1e-9);
}

// Within(p, d) against the truth (the distance to the line sampled every 5 cm, ends included) for random
// points around the hairpin, up to 40 m off: never no when the line is nearer than d (a vehicle that
// counts is never skipped), and no once it is farther by more than the chords' sagitta.
TEST(PathMatcher, WithinAgreesWithTheDistanceToTheLine) {
  const ReferenceLine line = Line("hairpin", 0.5);
  const PathMatcher matcher(line);
  std::vector<Eigen::Vector2d> dense;
  for (double s = 0.0; s <= line.length(); s += 0.05) dense.emplace_back(line.At(s).x, line.At(s).y);
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> along(0.0, line.length()), off(-40.0, 40.0);
  int near = 0, far = 0;
  for (int i = 0; i < 2000; ++i) {
    const Eigen::Vector2d p = Offset(line, along(rng), off(rng));
    double dist = INFINITY;
    for (const Eigen::Vector2d& q : dense) dist = std::min(dist, (p - q).norm());
    for (double d : {2.0, 6.0, 12.0}) {
      if (dist < d) {
        EXPECT_TRUE(matcher.Within(p, d)) << "distance " << dist << " d " << d;
        ++near;
      } else if (dist > d + 0.05) {
        EXPECT_FALSE(matcher.Within(p, d)) << "distance " << dist << " d " << d;
        ++far;
      }
    }
  }
  EXPECT_GT(near, 300);
  EXPECT_GT(far, 300);
}

TEST(PathMatcher, HairpinNeverJumpsToTheOtherLeg) {
  // Legs 12 m apart joined by R = 6 m; drive it with the offset sweeping +-5 m, as a vehicle would.
  const ReferenceLine line = Line("hairpin", 0.5);
  const PathMatcher matcher(line);
  double hint = 0.0;
  for (double s = 1.0; s < line.length() - 1.0; s += 0.3) {
    const double l = 5.0 * std::sin(s / 7.0);  // up to 5 m towards the other leg and away from it
    const Eigen::Vector2d p = Offset(line, s, l);
    const double heading = line.At(s).theta + 0.2 * std::cos(s / 7.0);
    const MatchResult m = matcher.Match(p, heading, hint);
    ASSERT_NEAR(m.ref.s, s, 1e-6) << "jumped at s=" << s << " l=" << l;
    ASSERT_NEAR(m.l, l, 1e-6);
    hint = m.ref.s;
  }
}

TEST(PathMatcher, HairpinColdMatchUsesHeading) {
  const ReferenceLine line = Line("hairpin", 0.5);
  const PathMatcher matcher(line);
  // A point midway between the legs: 6 m from each. The heading decides which leg.
  const double s_in = 30.0;  // on the first leg (heading 0)
  const Eigen::Vector2d p = Offset(line, s_in, 6.0);
  EXPECT_NEAR(matcher.MatchGlobal(p, 0.0).ref.s, s_in, 1e-6);
  const MatchResult other = matcher.MatchGlobal(p, kPi);
  EXPECT_NEAR(std::cos(other.ref.theta), -1.0, 1e-6);  // the return leg
  EXPECT_NEAR(std::abs(other.l), 6.0, 1e-6);
}

// A quarter circle, radius 50 m, heading from 0 (at the origin) to pi/2.
ReferenceLine QuarterArc() {
  std::vector<Eigen::Vector2d> pts;
  for (int i = 0; i <= 80; ++i) {
    const double a = -kPi / 2 + (kPi / 2) * i / 80.0;
    pts.emplace_back(50.0 * std::cos(a), 50.0 + 50.0 * std::sin(a));
  }
  return ReferenceLine::FromPolyline(pts);
}

TEST(PathMatcher, AHeadingTheLineNeverHasMatchesTheNearestPoint) {
  // Oncoming at 5pi/4: no part of the arc is within the gate, so the nearest point is the answer, exactly
  // as without a heading (the search stops at it instead of scanning the whole grid for a gated one).
  const ReferenceLine line = QuarterArc();
  const PathMatcher matcher(line);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> S(0.0, line.length()), L(-20.0, 20.0);
  for (int i = 0; i < 200; ++i) {
    const Eigen::Vector2d p = Offset(line, S(rng), L(rng));
    const MatchResult gated = matcher.MatchGlobal(p, 1.25 * kPi), plain = matcher.MatchGlobal(p, NAN);
    ASSERT_EQ(gated.ref.s, plain.ref.s) << i;
    ASSERT_EQ(gated.l, plain.l) << i;
  }
}

TEST(PathMatcher, AHeadingJustInsideTheGateStillFindsTheOnePartThatQualifies) {
  // At -pi/2 + 0.01 only the first 0.5 m of the arc (heading up to 0.01 rad) is within the 90 degree gate:
  // a point by the far end must match there, not at the nearest point.
  const ReferenceLine line = QuarterArc();
  const PathMatcher matcher(line);
  const Eigen::Vector2d p = Offset(line, 0.9 * line.length(), 1.0);
  const MatchResult m = matcher.MatchGlobal(p, -kPi / 2 + 0.01);
  EXPECT_LT(m.ref.theta, 0.011);
  EXPECT_LT(m.ref.s, 1.0);
  EXPECT_GT(matcher.MatchGlobal(p, NAN).ref.s, 0.8 * line.length());
}

TEST(PathMatcher, LostHintRecoversGlobally) {
  const ReferenceLine line = Line("tight_course", 0.5);
  const PathMatcher matcher(line);
  const double s = 120.0;
  const Eigen::Vector2d p = Offset(line, s, 1.0);
  for (const double bad_hint : {0.0, line.length(), s + 40.0, s - 30.0, static_cast<double>(NAN)}) {
    const MatchResult m = matcher.Match(p, line.At(s).theta, bad_hint);
    EXPECT_NEAR(m.ref.s, s, 1e-6) << bad_hint;
    EXPECT_FALSE(m.warm) << bad_hint;
  }
}

TEST(PathMatcher, ClosedLoopMatchesAcrossTheSeam) {
  std::vector<Eigen::Vector2d> circle;
  for (int i = 0; i <= 120; ++i) circle.emplace_back(40 * std::cos(2 * kPi * i / 120), 40 * std::sin(2 * kPi * i / 120));
  const ReferenceLine line = ReferenceLine::FromPolyline(circle);
  ASSERT_TRUE(line.closed());
  const PathMatcher matcher(line);
  double hint = line.length() - 3.0;
  for (double s = line.length() - 3.0; s < line.length() + 3.0; s += 0.2) {
    const MatchResult m = matcher.Match(Offset(line, s, -1.0), line.At(s).theta, hint);
    ASSERT_TRUE(m.warm);
    ASSERT_NEAR(line.Delta(m.ref.s, line.Wrap(s)), 0.0, 1e-7);
    ASSERT_GE(m.ref.s, 0.0);
    ASSERT_LT(m.ref.s, line.length());
    hint = m.ref.s;
  }
}

TEST(PathMatcher, PointsBeyondOpenEndsMatchOnTheExtension) {
  const ReferenceLine line = ReferenceLine::FromPolyline({{0, 0}, {50, 0}});
  const PathMatcher matcher(line);
  EXPECT_NEAR(matcher.MatchGlobal({-3, 1}, NAN).ref.s, -3.0, 1e-9);
  EXPECT_NEAR(matcher.MatchGlobal({58, -1}, NAN).ref.s, 58.0, 1e-9);
}

TEST(PathMatcher, FarPointsStillMatch) {
  const ReferenceLine line = Line("clothoid_road");
  const PathMatcher matcher(line);
  const Eigen::Vector2d p = Offset(line, 200.0, 0.0) + Eigen::Vector2d(3000, 3000);
  const MatchResult m = matcher.MatchGlobal(p, NAN);
  // The answer is the nearest point: no sample is closer.
  const double d = std::hypot(p.x() - m.ref.x, p.y() - m.ref.y);
  for (const auto& q : line.sample_points()) ASSERT_GE((q - p).norm(), d - 1e-6);
}

TEST(PathMatcher, WithoutHeadingTheWarmMatchIsTheNearestPoint) {
  // A road that loops over itself (an overpass in the plane), points every 12 m without heading. A row
  // matched on the other branch at the crossing used to warm-start the next one into a local minimum
  // tens of metres away, which was kept.
  std::vector<Eigen::Vector2d> pts;
  for (int i = 0; i <= 600; ++i) {
    const double t = -2.0 + 4.0 * kPi * i / 600.0;  // a trochoid: two loops, each crossing itself
    pts.emplace_back(40.0 * t - 90.0 * std::sin(t), -90.0 * std::cos(t));
  }
  const ReferenceLine line = ReferenceLine::FromPolyline(pts);
  const PathMatcher matcher(line);
  std::vector<Eigen::Vector2d> dense;  // brute-force nearest distance
  for (double s = 0.0; s <= line.length(); s += 0.02) dense.push_back(Offset(line, s, 0.0));
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> L(-3.0, 3.0), Start(0.0, 12.0);
  int warm = 0, rows = 0;
  for (int pass = 0; pass < 20; ++pass) {
    double hint = NAN;
    for (double s = Start(rng); s < line.length(); s += 12.0, ++rows) {
      const Eigen::Vector2d p = Offset(line, s, L(rng));
      const MatchResult m = matcher.Match(p, NAN, hint);
      double nearest = 1e300;
      for (const auto& q : dense) nearest = std::min(nearest, (q - p).norm());
      ASSERT_LE(std::abs(m.l), nearest + 1e-3) << "s=" << s << " matched s=" << m.ref.s << " hint " << hint;
      warm += m.warm;
      hint = m.ref.s;
    }
  }
  EXPECT_GT(warm, rows * 9 / 10);  // the check must not turn the warm starts into global searches
}

}  // namespace
}  // namespace ft
