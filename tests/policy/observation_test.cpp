// The two observation variants carry the same information in different frames.
#include "policy/learned/observation.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>

#include "plugin/geometry/curves.h"
#include "plugin/tracking/state_builder.h"

namespace ft {
namespace {

TrackingState StateOn(const ReferenceLine& line, double s, double l, double dtheta, double rotate,
                      Eigen::Vector2d shift) {
  // The same scene, rotated by `rotate` and shifted: build it on a transformed copy of the line.
  std::vector<Eigen::Vector2d> pts;
  const Eigen::Rotation2Dd R(rotate);
  for (double d = 0; d <= line.length(); d += 1.0) {
    const ReferencePoint p = line.At(d);
    pts.push_back(R * Eigen::Vector2d(p.x, p.y) + shift);
  }
  static std::vector<std::unique_ptr<ReferenceLine>> keep;  // the builder refers to its line
  keep.push_back(std::make_unique<ReferenceLine>(ReferenceLine::FromPolyline(pts)));
  const ReferenceLine& moved = *keep.back();
  const ReferencePoint r = moved.At(s);
  VehicleState vs;
  vs.x = r.x - l * std::sin(r.theta);
  vs.y = r.y + l * std::cos(r.theta);
  vs.theta = r.theta + dtheta;
  vs.v = 12.0;
  vs.steer = 0.05;
  StateBuilder b(moved, VehicleParams());
  return b.Build(vs, 15.0, 0.1, ControlAction{0.04, 0.5}, 30.0, 10.0);
}

// The actuator's recent history: the road-wheel angle one step ago and the commands 2-4 steps ago, the
// episode's first values until it has them, started again by Reset; both observations carry it.
TEST(Observation, CarriesTheSteeringHistoryFromTheBuilder) {
  const ReferenceLine line = ReferenceLine::FromPolyline(Points(IntegrateProfile(BuiltinProfile("clothoid_road"), 1.0)));
  StateBuilder b(line, VehicleParams());
  VehicleState vs;
  const ReferencePoint r = line.At(50.0);
  vs.x = r.x;
  vs.y = r.y;
  vs.theta = r.theta;
  vs.v = 10.0;
  const auto step = [&](double steer, double cmd) {
    vs.steer = steer;
    return b.Build(vs, 10.0, 0.1, ControlAction{cmd, 0.0});
  };
  TrackingState s = step(0.01, 0.1);
  EXPECT_EQ(s.prev_steer, 0.01);
  for (double c : s.older_steer_cmds) EXPECT_EQ(c, 0.1);
  step(0.02, 0.2);
  step(0.03, 0.3);
  s = step(0.04, 0.4);
  EXPECT_EQ(s.prev_steer_cmd, 0.4);
  EXPECT_EQ(s.older_steer_cmds[0], 0.3);
  EXPECT_EQ(s.older_steer_cmds[1], 0.2);
  EXPECT_EQ(s.older_steer_cmds[2], 0.1);
  EXPECT_EQ(s.prev_steer, 0.03);
  s = step(0.05, 0.5);
  EXPECT_EQ(s.older_steer_cmds[2], 0.2);
  Eigen::VectorXd f, c;
  BuildObservation(ObservationKind::kFrenet, s, &f);
  BuildObservation(ObservationKind::kCartesian, s, &c);
  EXPECT_EQ(f(17), 0.04);
  EXPECT_EQ(f(18), 0.4);
  EXPECT_EQ(f(20), 0.2);
  EXPECT_EQ(c(24), 0.04);
  EXPECT_EQ(c(27), 0.2);
  Eigen::VectorXf signs;
  ASSERT_TRUE(ObservationMirror(ObservationKind::kFrenet, &signs));
  for (int i = 17; i < 21; ++i) EXPECT_EQ(signs(i), -1.0f) << i;
  b.Reset();
  s = step(0.06, -0.1);
  EXPECT_EQ(s.prev_steer, 0.06);
  for (double v : s.older_steer_cmds) EXPECT_EQ(v, -0.1);
}

TEST(Observation, FrenetIsInvariantToRotationAndShiftCartesianIsNot) {
  const ReferenceLine line = ReferenceLine::FromPolyline(Points(IntegrateProfile(BuiltinProfile("clothoid_road"), 1.0)));
  const TrackingState a = StateOn(line, 150.0, 0.4, 0.03, 0.0, {0, 0});
  const TrackingState b = StateOn(line, 150.0, 0.4, 0.03, 1.1, {500, -200});
  Eigen::VectorXd fa, fb, ca, cb;
  BuildObservation(ObservationKind::kFrenet, a, &fa);
  BuildObservation(ObservationKind::kFrenet, b, &fb);
  BuildObservation(ObservationKind::kCartesian, a, &ca);
  BuildObservation(ObservationKind::kCartesian, b, &cb);
  ASSERT_EQ(fa.size(), kFrenetObservationSize);
  ASSERT_EQ(ca.size(), kCartesianObservationSize);
  EXPECT_LT((fa - fb).cwiseAbs().maxCoeff(), 1e-4);
  EXPECT_GT((ca - cb).cwiseAbs().maxCoeff(), 0.5);  // headings and offsets turned with the scene
  EXPECT_NEAR(fa(0), 0.4, 1e-6);                    // l
  EXPECT_NEAR(fa(2), 0.03, 1e-6);                   // heading error
  // The Cartesian offsets are the Frenet offset rotated into the global frame: same length.
  EXPECT_NEAR(std::hypot(ca(4), ca(5)), 0.4, 1e-6);
  EXPECT_NEAR(std::hypot(cb(4), cb(5)), 0.4, 1e-6);
  // Leader and command values are shared.
  EXPECT_EQ(fa(14), 30.0);
  EXPECT_EQ(ca(21), 30.0);
  EXPECT_EQ(fa(15), 2.0);
}

}  // namespace
}  // namespace ft

#include "policy/learned/learned_controller.h"

namespace ft {
namespace {

// The learned action is a residual on the curvature feed-forward where the rear axle will be when the
// command takes effect (kFeedForwardLead s ahead at the current speed): a = 0 steers atan(L kappa) there,
// a = +-1 adds +-kResidualSteer, the sum is clamped to max_steer, and speed stays with the shared
// longitudinal law.
TEST(LearnedAction, ResidualOnTheCurvatureFeedForward) {
  VehicleParams v;
  TrackingState s;
  s.preview_step = 1.0;
  s.v_ref = 15.0;
  const auto curvature_only_at = [&](int at) {
    for (int i = 0; i < kPreviewPoints; ++i) {
      s.preview[static_cast<size_t>(i)].ds = i;
      s.preview[static_cast<size_t>(i)].kappa = i == at ? 0.02 : 0.5;
    }
  };
  // At walking pace the command takes effect within half a metre: the matched point's curvature, not the
  // one a wheelbase ahead.
  s.v = 1.5;
  curvature_only_at(0);
  EXPECT_NEAR(MapLearnedAction(0.0f, s, v).steer, std::atan(v.wheelbase * 0.02), 1e-12);
  s.v = 12.0;
  curvature_only_at(4);  // 12 m/s * 0.3 s = 3.6 m, the point 4 m ahead
  const double ff = std::atan(v.wheelbase * 0.02);
  EXPECT_NEAR(MapLearnedAction(0.0f, s, v).steer, ff, 1e-12);
  EXPECT_NEAR(MapLearnedAction(1.0f, s, v).steer, ff + kResidualSteer, 1e-12);
  EXPECT_NEAR(MapLearnedAction(-0.5f, s, v).steer, ff - 0.5 * kResidualSteer, 1e-7);
  EXPECT_NEAR(MapLearnedAction(7.0f, s, v).steer, ff + kResidualSteer, 1e-12);  // the action is clipped to [-1, 1]
  EXPECT_DOUBLE_EQ(MapLearnedAction(0.3f, s, v).accel, LongitudinalAccel(s, v, LongitudinalGains()));
  // The feed-forward and residual together never pass the steering limit.
  for (auto& p : s.preview) p.kappa = 1.0;
  EXPECT_DOUBLE_EQ(MapLearnedAction(1.0f, s, v).steer, v.max_steer);
  // The feedforward controller is that mapping with a zero residual.
  FeedforwardController ffc(v);
  EXPECT_EQ(ffc.Act(s).steer, MapLearnedAction(0.0f, s, v).steer);
}

}  // namespace
}  // namespace ft
