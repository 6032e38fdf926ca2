// Cleaning stitched lane lines and easing corners: the repairs real (OpenStreetMap) nets need.
#include "plugin/geometry/polyline_clean.h"

#include <gtest/gtest.h>

#include <cmath>

#include "plugin/geometry/reference_line.h"

namespace ft::test {
namespace {

using Points = std::vector<Eigen::Vector2d>;

double MaxCurvature(const ReferenceLine& line) {
  double k = 0.0;
  for (double s = 0.0; s <= line.length(); s += 0.05) k = std::max(k, std::abs(line.At(s).kappa));
  return k;
}

TEST(PolylineClean, DropsTheOverlapAtALaneJoint) {
  // Lane 0 ends 1 m past where lane 1 starts, as OSM imports do: the stitched line steps back.
  const Points pts = {{0, 0}, {20, 0}, {41, 0}, {40, 0.05}, {60, 0.1}, {80, 0.1}};
  const std::vector<int> piece = {0, 0, 0, 1, 1, 1};
  const CleanedPolyline c = CleanPolyline(pts, piece);
  ASSERT_EQ(c.points.size(), 5u);
  EXPECT_EQ(c.points[2], Eigen::Vector2d(40, 0.05));
  ASSERT_EQ(c.repairs.size(), 1u);
  EXPECT_EQ(c.repairs[0].kind, PolylineRepair::Kind::kBackTrack);
  EXPECT_EQ(c.repairs[0].piece, 0);
  EXPECT_EQ(c.repairs[0].at, Eigen::Vector2d(41, 0));
  // What is left never turns back.
  for (size_t i = 1; i + 1 < c.points.size(); ++i) {
    EXPECT_GT((c.points[i] - c.points[i - 1]).dot(c.points[i + 1] - c.points[i]), 0.0) << i;
  }
}

TEST(PolylineClean, MergesMicroEdgesButNotExactJoints) {
  // A 0.2 m micro-edge whose direction is noise, and an exact joint (lane end == next lane start).
  const Points pts = {{0, 0}, {10, 0}, {10, 0}, {10.1, 0.15}, {10.2, 0.0}, {20, 0}};
  const std::vector<int> piece = {0, 0, 1, 1, 2, 2};
  const CleanedPolyline c = CleanPolyline(pts, piece);
  EXPECT_EQ(c.points, (Points{{0, 0}, {10, 0}, {20, 0}}));
  ASSERT_EQ(c.repairs.size(), 2u);  // the two micro-edge points, not the exact joint
  for (const PolylineRepair& r : c.repairs) EXPECT_EQ(r.kind, PolylineRepair::Kind::kMerged);
}

TEST(ReferenceLine, RightAngleVertexIsACornerNotAReversal) {
  // 90 deg at one vertex is a sharp corner; only more than 135 deg is refused as turning back.
  const Points corner = {{0, 0}, {10, 0}, {20, 0}, {20, 10}, {20, 20}};
  ReferenceLine::Options o;
  o.tolerance = 3.0;
  EXPECT_NO_THROW(ReferenceLine::FromPolyline(corner, o));
}

TEST(ReferenceLine, EasesACornerToTheCurvatureLimit) {
  const Points corner = {{0, 0}, {10, 0}, {20, 0}, {30, 0}, {30, 10}, {30, 20}, {30, 30}};
  const double kmax = 1.0 / 6.0;
  ReferenceLine::Options plain;
  plain.tolerance = 3.0;
  const ReferenceLine sharp = ReferenceLine::FromPolyline(corner, plain);
  EXPECT_GT(MaxCurvature(sharp), 2.0 * kmax);  // without easing the fit bends far tighter than a car can

  ReferenceLine::Options eased = plain;
  eased.max_curvature = kmax;
  eased.ease_tolerance = 4.0;  // a true R = 6 m arc passes 2.49 m inside the vertex; easing gives 3.8 m
  const ReferenceLine line = ReferenceLine::FromPolyline(corner, eased);
  EXPECT_LE(MaxCurvature(line), 1.1 * kmax);
  ASSERT_FALSE(line.eased().empty());
  bool corner_eased = false;
  for (const auto& v : line.eased()) {
    EXPECT_LE(v.deviation, 4.0);
    corner_eased |= v.index == 3;
  }
  EXPECT_TRUE(corner_eased);
  // Away from the corner the line still passes through the lane points.
  EXPECT_NEAR(line.At(1.0).y, 0.0, 0.02);
  EXPECT_NEAR(line.At(line.length() - 1.0).x, 30.0, 0.02);
}

TEST(ReferenceLine, CornerTooTightToEaseWithinTheToleranceIsAClearError) {
  const Points corner = {{0, 0}, {10, 0}, {20, 0}, {30, 0}, {30, 10}, {30, 20}, {30, 30}};
  ReferenceLine::Options o;
  o.tolerance = 3.0;
  o.max_curvature = 1.0 / 6.0;
  o.ease_tolerance = 0.5;
  try {
    ReferenceLine::FromPolyline(corner, o);
    FAIL() << "accepted";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("leaves the lane by"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace ft::test
