#include "plugin/geometry/lane_pose.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace ft {
namespace {

// An arc of radius 40 m through 90 degrees in 1-degree chords, climbing 3 m (SUMO measures along in 3D),
// with SUMO's lane length 2% longer than the shape (as netconvert leaves junction lanes).
std::vector<std::array<double, 3>> ArcShape() {
  std::vector<std::array<double, 3>> s;
  for (int k = 0; k <= 90; ++k) {
    const double a = k * 3.14159265358979323846 / 180.0;
    s.push_back({40.0 * std::sin(a), 40.0 - 40.0 * std::cos(a), 3.0 * k / 90.0});
  }
  return s;
}

double ShapeLength3(const std::vector<std::array<double, 3>>& s) {
  double t = 0.0;
  for (size_t i = 1; i < s.size(); ++i) {
    t += std::hypot(std::hypot(s[i][0] - s[i - 1][0], s[i][1] - s[i - 1][1]), s[i][2] - s[i - 1][2]);
  }
  return t;
}

TEST(LanePose, RoundTripsThroughSumosFormulaOnACurve) {
  const auto shape = ArcShape();
  const double length = 1.02 * ShapeLength3(shape);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> along(0.5, length - 0.5), side(-1.6, 1.6);
  for (int n = 0; n < 2000; ++n) {
    const double pos = along(rng), lat = side(rng);
    const Eigen::Vector2d p = LanePointAt(shape, length, pos, lat);
    const LanePose q = LanePoseOf(shape, length, p);
    // Inside the arc's chords every point is on one segment's strip: exact up to rounding.
    ASSERT_LT((LanePointAt(shape, length, q.pos, q.pos_lat) - p).norm(), 1e-9) << pos << " " << lat;
    ASSERT_LT(q.error, 1e-9);
  }
}

TEST(LanePose, LeftIsPositiveAndPositionIsInSumosLaneUnits) {
  // A straight lane along +x, 100 m of shape, 110 m of SUMO length.
  const std::vector<std::array<double, 3>> shape{{0, 0, 0}, {100, 0, 0}};
  const LanePose q = LanePoseOf(shape, 110.0, Eigen::Vector2d(50.0, 0.7));
  EXPECT_NEAR(q.pos, 55.0, 1e-12);
  EXPECT_NEAR(q.pos_lat, 0.7, 1e-12);
  EXPECT_NEAR(LanePointAt(shape, 110.0, 55.0, -0.7).y(), -0.7, 1e-12);
}

TEST(LanePose, OutsideACornerTheErrorSaysHowFarSumoCannotFollow) {
  // A right angle: a point beyond the corner on its outside lies on neither segment's strip.
  const std::vector<std::array<double, 3>> shape{{0, 0, 0}, {10, 0, 0}, {10, -10, 0}};
  const LanePose q = LanePoseOf(shape, 20.0, Eigen::Vector2d(11.0, 1.0));
  EXPECT_NEAR(q.error, 1.0, 1e-12);
  // Past the lane's end likewise.
  EXPECT_NEAR(LanePoseOf(shape, 20.0, Eigen::Vector2d(10.0, -12.5)).error, 2.5, 1e-12);
}

TEST(LanePose, RefusesAShapeWithoutLength) {
  EXPECT_THROW(LanePoseOf({{0, 0, 0}}, 5.0, Eigen::Vector2d(0, 0)), std::invalid_argument);
  EXPECT_THROW(LanePoseOf({{0, 0, 0}, {1, 0, 0}}, 0.0, Eigen::Vector2d(0, 0)), std::invalid_argument);
}

}  // namespace
}  // namespace ft
