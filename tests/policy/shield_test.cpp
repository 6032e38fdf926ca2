// The safety shield and the on-line actuator estimate, on the offline harness (no SUMO).
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "plugin/geometry/curves.h"
#include "plugin/tracking/offline_run.h"
#include "plugin/vehicle/vehicle_model.h"
#include "policy/control/actuator_estimate.h"
#include "policy/control/steering_actuator.h"
#include "policy/controller_factory.h"
#include "policy/safety/shield.h"

namespace ft {
namespace {

constexpr double kLane = 3.5;  // m

const ReferenceLine& ClothoidRoad() {
  static const ReferenceLine line =
      ReferenceLine::FromPolyline(Points(IntegrateProfile(BuiltinProfile("clothoid_road"), 1.0)));
  return line;
}

// A controller behind the shield, on a road of lanes kLane wide (the harness knows no lanes).
class Shielded final : public Controller {
 public:
  Shielded(std::unique_ptr<Controller> inner, SafetyShield* shield) : inner_(std::move(inner)), shield_(shield) {}
  std::string name() const override { return inner_->name(); }
  void Reset() override {
    inner_->Reset();
    if (shield_) shield_->Reset();
  }
  ControlAction Act(const TrackingState& state) override {
    TrackingState s = state;
    s.lane_width = kLane;
    const ControlAction c = inner_->Act(s);
    return shield_ ? shield_->Filter(s, c) : c;
  }

 private:
  std::unique_ptr<Controller> inner_;
  SafetyShield* shield_;
};

struct Drive {
  OfflineResult result;
  long interventions = 0;
  double time_share = 0.0;
  ActuatorParams estimate;
};

// `name` told the nominal actuator drives the dynamic plant whose actuator is `real`, behind the shield or not.
Drive DriveOn(const std::string& name, double speed, const ActuatorParams& real, bool shield) {
  OfflineConfig cfg;
  cfg.actuator = real;
  cfg.plant = VehicleModel::Kind::kDynamic;
  cfg.speed = speed;
  cfg.dt = 0.1;
  cfg.diverge_l = 3.0;
  const ActuatorParams told{0.2, 0.1};
  const VehicleParams vehicle = cfg.vehicle;
  SafetyShield s(ShieldParams{}, vehicle, told, TyreParams{}, true, [vehicle](const ActuatorParams& a) {
    return MakeController("mpc_dynamic", ControllerConfig{vehicle, a});
  });
  Shielded c(MakeController(name, ControllerConfig{vehicle, told}), shield ? &s : nullptr);
  Drive d;
  d.result = RunOffline(ClothoidRoad(), c, cfg);
  d.interventions = s.interventions();
  d.time_share = s.time_share();
  d.estimate = s.actuator_estimate();
  return d;
}

// A controller that drives well is left alone: the prediction must not condemn good commands.
TEST(Shield, LeavesAGoodControllerAlone) {
  for (const double speed : {10.0, 20.0}) {
    const Drive d = DriveOn("mpc_dynamic", speed, {0.2, 0.1}, true);
    ASSERT_TRUE(d.result.metrics.completed) << speed;
    EXPECT_EQ(d.interventions, 0) << speed;
    EXPECT_EQ(d.time_share, 0.0) << speed;
  }
}

// mpc told the nominal actuator oscillates off its lane when the wheel is twice as slow; behind the shield,
// whose fallback is built for the actuator it estimates, it stays in the lane.
TEST(Shield, KeepsAControllerToldTheWrongActuatorInItsLane) {
  const ActuatorParams slow{0.4, 0.3};
  const VehicleParams vehicle;
  const double inside = kLane / 2 - vehicle.width / 2;  // m of |l| at which the body reaches the lane's edge
  const Drive off = DriveOn("mpc", 20.0, slow, false);
  EXPECT_TRUE(off.result.diverged || off.result.metrics.lateral_max_m > inside)
      << "the unshielded drive stayed in its lane: the test shows nothing (max |l| "
      << off.result.metrics.lateral_max_m << " m)";
  const Drive on = DriveOn("mpc", 20.0, slow, true);
  ASSERT_FALSE(on.result.diverged);
  EXPECT_TRUE(on.result.metrics.completed);
  EXPECT_LT(on.result.metrics.lateral_max_m, inside) << "the body left the lane";
  EXPECT_GE(on.interventions, 1);
  EXPECT_GT(on.time_share, 0.0);
  EXPECT_LT(on.time_share, 1.0);
  EXPECT_NEAR(on.estimate.lag, slow.lag, 1e-9);
  EXPECT_NEAR(on.estimate.delay, slow.delay, 1e-9);
}

TEST(ActuatorEstimate, FindsTheLagAndDelayOfAWheelThatMoves) {
  const VehicleParams vehicle;
  for (const ActuatorParams truth : {ActuatorParams{0.4, 0.3}, ActuatorParams{0.05, 0.0}, ActuatorParams{0.2, 0.1}}) {
    SteeringActuator wheel(truth, vehicle);
    wheel.Reset(0.0);
    ActuatorEstimate est(ActuatorParams{0.2, 0.1}, vehicle);
    double t = 0.0;
    for (int k = 0; k < 60; ++k, t += 0.1) {
      const double u = 0.1 * std::sin(0.9 * t) + (k % 7 == 0 ? 0.05 : 0.0);
      est.Add(t, wheel.angle(), u);
      wheel.Command(t, u);
      for (int i = 0; i < 10; ++i) wheel.Advance(t + i * 0.01, 0.01);
    }
    ASSERT_TRUE(est.identified());
    EXPECT_NEAR(est.estimate().lag, truth.lag, 1e-9) << truth.lag << "/" << truth.delay;
    EXPECT_NEAR(est.estimate().delay, truth.delay, 1e-9) << truth.lag << "/" << truth.delay;
  }
}

TEST(ActuatorEstimate, AHeldWheelKeepsThePrior) {
  const ActuatorParams prior{0.3, 0.2};
  ActuatorEstimate est(prior, VehicleParams{});
  for (int k = 0; k < 60; ++k) est.Add(0.1 * k, 0.02, 0.02);
  EXPECT_FALSE(est.identified());
  EXPECT_EQ(est.estimate().lag, prior.lag);
  EXPECT_EQ(est.estimate().delay, prior.delay);
}

// Closing on the leader under the time-to-collision bound caps the acceleration; a far leader changes nothing.
TEST(Shield, BrakesWhenTheTimeToCollisionFallsUnderItsBound) {
  const VehicleParams vehicle;
  SafetyShield s(ShieldParams{}, vehicle, ActuatorParams{}, TyreParams{}, false, [vehicle](const ActuatorParams& a) {
    return MakeController("mpc", ControllerConfig{vehicle, a});
  });
  s.Reset();
  TrackingState st;
  st.v = 15.0;
  st.lane_width = kLane;
  st.leader_speed = 5.0;
  st.leader_gap = 100.0;  // 10 s away
  EXPECT_EQ(s.Filter(st, ControlAction{0.0, 1.0}).accel, 1.0);
  st.t += 0.1;
  st.leader_gap = 12.0;  // 1.2 s: match its speed 10 m before the standstill gap
  const ControlAction c = s.Filter(st, ControlAction{0.0, 1.0});
  EXPECT_NEAR(c.accel, -10.0 * 10.0 / (2 * (12.0 - ShieldParams{}.min_gap)), 1e-12);
  EXPECT_EQ(c.steer, 0.0);
  EXPECT_EQ(s.interventions(), 1);
  EXPECT_EQ(s.fallback_steps(), 1);
  EXPECT_EQ(s.steps(), 2);
  st.t += 0.1;
  EXPECT_EQ(s.Filter(st, ControlAction{0.0, -6.0}).accel, -6.0);  // braking harder already: left alone
  EXPECT_EQ(s.fallback_steps(), 1);
}

}  // namespace
}  // namespace ft
