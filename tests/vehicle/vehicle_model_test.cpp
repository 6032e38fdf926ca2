// The vehicle models and the steering actuator against closed forms and their limits.
#include "plugin/vehicle/vehicle_model.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "common/math.h"
#include "policy/control/steering_actuator.h"

namespace ft {
namespace {

TEST(VehicleModel, KinematicCircleMatchesClosedForm) {
  VehicleParams p;
  VehicleModel m(VehicleModel::Kind::kKinematic, p, ActuatorParams{0.0, 0.0});
  VehicleState s;
  s.v = 8.0;
  s.steer = 0.2;
  m.Reset(s);
  const double R = p.wheelbase / std::tan(0.2);
  for (int k = 0; k < 400; ++k) m.Step({0.2, 0.0}, 0.05);  // 20 s, several laps
  const double t = m.state().t, phi = 8.0 * t / R;
  EXPECT_NEAR(t, 20.0, 1e-9);
  EXPECT_NEAR(m.state().x, R * std::sin(phi), 1e-6);
  EXPECT_NEAR(m.state().y, R * (1.0 - std::cos(phi)), 1e-6);
  EXPECT_NEAR(std::remainder(m.state().theta - phi, 2 * kPi), 0.0, 1e-9);
  EXPECT_NEAR(m.state().yaw_rate, 8.0 / R, 1e-12);
  EXPECT_NEAR(m.state().lat_accel, 64.0 / R, 1e-9);
}

TEST(VehicleModel, StraightLineWithAcceleration) {
  VehicleParams p;
  VehicleModel m(VehicleModel::Kind::kKinematic, p, ActuatorParams{0.0, 0.0});
  VehicleState s;
  s.v = 5.0;
  m.Reset(s);
  for (int k = 0; k < 20; ++k) m.Step({0.0, 2.0}, 0.1);  // 2 s at 2 m/s^2
  EXPECT_NEAR(m.state().v, 9.0, 1e-9);
  EXPECT_NEAR(m.state().x, 5.0 * 2.0 + 0.5 * 2.0 * 4.0, 1e-9);
  // Acceleration is clamped to the limits; braking stops at standstill, no reversing.
  m.Step({0.0, 100.0}, 0.1);
  EXPECT_NEAR(m.state().v, 9.0 + 0.1 * p.max_accel, 1e-9);
  for (int k = 0; k < 50; ++k) m.Step({0.0, -100.0}, 0.1);
  EXPECT_EQ(m.state().v, 0.0);
  const double x = m.state().x;
  m.Step({0.0, -5.0}, 0.1);
  EXPECT_EQ(m.state().x, x);
}

TEST(SteeringActuator, DelayThenFirstOrderLag) {
  VehicleParams p;
  p.max_steer_rate = 10.0;  // out of the way for this check
  SteeringActuator a(ActuatorParams{0.2, 0.1}, p);
  a.Reset(0.0);
  a.Command(0.0, 0.1);
  const double h = 0.001;
  double t = 0.0;
  for (int k = 0; k < 1000; ++k) {
    const double angle = a.Advance(t, h);
    t += h;
    const double expected = t <= 0.1 + 1e-9 ? 0.0 : 0.1 * (1.0 - std::exp(-(t - 0.1) / 0.2));
    ASSERT_NEAR(angle, expected, 1e-9) << "t=" << t;
  }
}

TEST(SteeringActuator, RateAndAngleLimitsNeverExceeded) {
  VehicleParams p;
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  for (const ActuatorParams act : {ActuatorParams{0.0, 0.0}, ActuatorParams{0.2, 0.1}, ActuatorParams{0.05, 0.3}}) {
    SteeringActuator a(act, p);
    a.Reset(0.0);
    double t = 0.0, prev = 0.0;
    for (int k = 0; k < 20000; ++k) {
      if (k % 50 == 0) a.Command(t, 2.0 * U(rng));  // commands beyond the angle limit too
      const double angle = a.Advance(t, 0.002);
      t += 0.002;
      ASSERT_LE(std::abs(angle), p.max_steer + 1e-12);
      ASSERT_LE(std::abs(angle - prev), p.max_steer_rate * 0.002 + 1e-12);
      prev = angle;
    }
  }
}

TEST(VehicleModel, DynamicSteadyYawRateMatchesUndersteerGradient) {
  // Linear tyres, steady cornering: r = v delta / (L + K v^2), K = m (lr / Cf - lf / Cr) / L.
  VehicleParams p;
  const TyreParams t;
  const double lr = p.wheelbase - t.cg_to_front;
  const double K = t.mass * (lr / t.cornering_front - t.cg_to_front / t.cornering_rear) / p.wheelbase;
  for (const double v : {8.0, 15.0, 25.0}) {
    VehicleModel dyn(VehicleModel::Kind::kDynamic, p, ActuatorParams{0.0, 0.0});
    VehicleState s;
    s.v = v;
    s.steer = 0.02;
    dyn.Reset(s);
    for (int k = 0; k < 200; ++k) dyn.Step({0.02, 0.0}, 0.05);
    EXPECT_NEAR(dyn.state().yaw_rate, v * 0.02 / (p.wheelbase + K * v * v), 1e-3 * v * 0.02 / p.wheelbase) << v;
  }
}

TEST(VehicleModel, DynamicUndersteersOnACircle) {
  // Steady cornering with the front axle's cornering stiffness below the rear's: the radius grows with speed.
  VehicleParams p;
  const auto radius = [&](double v) {
    VehicleModel dyn(VehicleModel::Kind::kDynamic, p, ActuatorParams{0.0, 0.0});
    VehicleState s;
    s.v = v;
    s.steer = 0.05;
    dyn.Reset(s);
    for (int k = 0; k < 200; ++k) dyn.Step({0.05, 0.0}, 0.05);
    return v / dyn.state().yaw_rate;
  };
  const double kinematic_r = p.wheelbase / std::tan(0.05);
  EXPECT_GT(radius(10.0), kinematic_r);
  EXPECT_GT(radius(20.0), radius(10.0));
}

// The tyres saturate: asked for more lateral acceleration than the road gives (20 m/s on a 0.1 rad
// steer is 13.8 m/s^2 for the kinematic model), the dynamic one settles at about mu g and runs wide. (v r
// is the lateral acceleration in steady cornering; while the slip builds up it may overshoot.)
TEST(VehicleModel, DynamicTyresSaturateAtTheFrictionLimit) {
  VehicleParams p;
  const auto settled = [&](VehicleModel::Kind kind, double friction) {
    TyreParams t;
    t.friction = friction;
    VehicleModel m(kind, p, ActuatorParams{0.0, 0.0}, t);
    VehicleState s;
    s.v = 20.0;
    m.Reset(s);
    for (int k = 0; k < 400; ++k) m.Step({0.1, 0.0}, 0.05);  // 20 s: with both axles at the limit it drifts for a while
    return m.state().lat_accel;
  };
  EXPECT_GT(settled(VehicleModel::Kind::kKinematic, 0.9), 13.0);
  for (const double mu : {0.9, 0.4}) {
    const double a = settled(VehicleModel::Kind::kDynamic, mu);
    EXPECT_LT(a, mu * 9.81 * 1.01) << mu;
    EXPECT_GT(a, mu * 9.81 * 0.9) << mu;  // at the limit, not far below it
  }
}

}  // namespace
}  // namespace ft
