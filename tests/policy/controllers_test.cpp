// The classic controllers on the offline harness (pure: no SUMO), and their numerical parts.
#include <gtest/gtest.h>

#include <Eigen/Dense>

#include <cmath>

#include "common/errors.h"
#include "plugin/geometry/curves.h"
#include "plugin/tracking/offline_run.h"
#include "plugin/vehicle/vehicle_model.h"
#include "policy/classic/dynamic_model.h"
#include "policy/classic/linear_model.h"
#include "policy/classic/qp_admm.h"
#include "policy/control/steering_actuator.h"
#include "policy/controller_factory.h"
#include "policy/learned/action_map.h"

namespace ft {
namespace {

const ReferenceLine& ClothoidRoad() {
  static const ReferenceLine line =
      ReferenceLine::FromPolyline(Points(IntegrateProfile(BuiltinProfile("clothoid_road"), 1.0)));
  return line;
}

// `actuator`: the vehicle's; `assumed`: the one the controller predicts with.
OfflineResult RunController(const std::string& name, double speed, ActuatorParams actuator, ActuatorParams assumed,
                            bool trace = false, VehicleModel::Kind plant = VehicleModel::Kind::kKinematic) {
  OfflineConfig cfg;
  cfg.actuator = actuator;
  cfg.plant = plant;
  cfg.speed = speed;
  cfg.keep_trace = trace;
  auto c = MakeController(name, ControllerConfig{cfg.vehicle, assumed});
  return RunOffline(ClothoidRoad(), *c, cfg);
}

// Each on the plant its model describes: the dynamic-model ones on the dynamic bicycle.
TEST(Controllers, IdealActuatorEveryControllerTracksClothoidRoadAt10) {
  for (const std::string& name : TunableControllerNames()) {
    const bool dynamic = name.find("_dynamic") != std::string::npos;
    const OfflineResult r = RunController(name, 10.0, {0.0, 0.0}, {0.0, 0.0}, false,
                                          dynamic ? VehicleModel::Kind::kDynamic : VehicleModel::Kind::kKinematic);
    ASSERT_TRUE(r.metrics.completed) << name;
    ASSERT_FALSE(r.diverged) << name;
    // Each at its own reference point: Stanley regulates the front axle.
    const double rmse = name == "stanley" ? r.metrics.front_lateral_rmse_m : r.metrics.lateral_rmse_m;
    EXPECT_LE(rmse, 0.02) << name;
    EXPECT_NEAR(r.metrics.mean_speed_mps, 10.0, 0.5) << name;
  }
}

TEST(Controllers, NominalActuatorAt20MpcBeatsPurePursuitBeatsStanley) {
  const ActuatorParams nominal{0.2, 0.1};
  const OfflineResult mpc = RunController("mpc", 20.0, nominal, nominal);
  const OfflineResult pp = RunController("pure_pursuit", 20.0, nominal, nominal);
  const OfflineResult stanley = RunController("stanley", 20.0, nominal, nominal);
  ASSERT_TRUE(mpc.metrics.completed && pp.metrics.completed && stanley.metrics.completed);
  EXPECT_LT(mpc.metrics.lateral_rmse_m, pp.metrics.lateral_rmse_m);
  EXPECT_LT(pp.metrics.lateral_rmse_m, stanley.metrics.lateral_rmse_m);
}

// On the dynamic plant the kinematic models miss the tyres' slip and the understeer; the dynamic ones
// (with the plant's own parameters) do not.
TEST(Controllers, OnTheDynamicPlantTheDynamicModelsTrackCloserThanTheKinematicOnes) {
  const ActuatorParams nominal{0.2, 0.1};
  for (const double speed : {10.0, 20.0}) {
    for (const std::string name : {"lqr", "mpc"}) {
      const OfflineResult kin = RunController(name, speed, nominal, nominal, false, VehicleModel::Kind::kDynamic);
      const OfflineResult dyn =
          RunController(name + "_dynamic", speed, nominal, nominal, false, VehicleModel::Kind::kDynamic);
      ASSERT_TRUE(kin.metrics.completed && dyn.metrics.completed) << name << " at " << speed;
      EXPECT_LT(dyn.metrics.lateral_rmse_m, 0.5 * kin.metrics.lateral_rmse_m)
          << name << " at " << speed << ": " << dyn.metrics.lateral_rmse_m << " vs " << kin.metrics.lateral_rmse_m;
    }
  }
}

// A learned controller's action mapping with a constant action, as a controller.
class ConstantAction final : public Controller {
 public:
  ConstantAction(ResidualBase base, float a, const VehicleParams& v, const ActuatorParams& told)
      : map_({base}, v, told), a_(a) {}
  std::string name() const override { return "constant"; }
  void Reset() override { map_.Reset(); }
  ControlAction Act(const TrackingState& s) override { return map_.Map(a_, s); }

 private:
  LearnedActionMap map_;
  float a_;
};

// ddpg_mpc's base: with a zero residual it is mpc_dynamic where the actuator is the one it was told of, and
// where it is slower it still tracks (mpc_dynamic told the nominal one does not), as it estimates it.
TEST(LearnedActionMap, TheMpcBaseIsMpcDynamicAndFindsASlowerActuator) {
  const ActuatorParams nominal{0.2, 0.1}, slow{0.4, 0.3};
  const auto run = [](Controller& c, ActuatorParams actuator, double speed) {
    OfflineConfig cfg;
    cfg.actuator = actuator;
    cfg.plant = VehicleModel::Kind::kDynamic;
    cfg.speed = speed;
    cfg.keep_trace = true;
    return RunOffline(ClothoidRoad(), c, cfg);
  };
  for (const double speed : {10.0, 20.0}) {
    OfflineConfig cfg;
    ConstantAction base(ResidualBase::kMpcDynamic, 0.0f, cfg.vehicle, nominal);
    const OfflineResult b = run(base, nominal, speed);
    const OfflineResult mpc = RunController("mpc_dynamic", speed, nominal, nominal, false, VehicleModel::Kind::kDynamic);
    ASSERT_TRUE(b.metrics.completed && mpc.metrics.completed) << speed;
    EXPECT_NEAR(b.metrics.lateral_rmse_m, mpc.metrics.lateral_rmse_m, 1e-9) << speed;

    ConstantAction adaptive(ResidualBase::kMpcDynamic, 0.0f, cfg.vehicle, nominal);
    const OfflineResult a = run(adaptive, slow, speed);
    const OfflineResult told = RunController("mpc_dynamic", speed, slow, nominal, false, VehicleModel::Kind::kDynamic);
    ASSERT_TRUE(a.metrics.completed) << speed;
    EXPECT_LT(a.metrics.lateral_max_m, 0.5) << speed;
    EXPECT_GT(told.metrics.lateral_max_m, 2.0 * a.metrics.lateral_max_m) << speed;
  }
  // The residual is a * 0.05 rad on the base's command (the feed-forward's 0.15).
  OfflineConfig cfg;
  ConstantAction zero(ResidualBase::kMpcDynamic, 0.0f, cfg.vehicle, nominal);
  ConstantAction full(ResidualBase::kMpcDynamic, 1.0f, cfg.vehicle, nominal);
  TrackingState s;
  s.v = 10.0;
  EXPECT_NEAR(full.Act(s).steer - zero.Act(s).steer, 0.05, 1e-12);
  EXPECT_EQ(ResidualRange(ResidualBase::kFeedForward), 0.15);
}

TEST(Controllers, SteeringLimitsNeverExceeded) {
  VehicleParams p;
  double hardest = 0.0;
  for (const std::string& name : TunableControllerNames()) {
    // A sharp start offset and the tight course push every law to its limits.
    OfflineConfig cfg;
    cfg.actuator = {0.2, 0.1};
    cfg.speed = 15.0;
    cfg.start_l = 2.0;
    cfg.keep_trace = true;
    const ReferenceLine line = ReferenceLine::FromPolyline(Points(IntegrateProfile(BuiltinProfile("tight_course"), 1.0)));
    auto c = MakeController(name, ControllerConfig{cfg.vehicle, cfg.actuator});
    const OfflineResult r = RunOffline(line, *c, cfg);
    ASSERT_GT(r.trace.size(), 100u) << name;
    double max_rate = 0.0, max_steer = 0.0;
    for (size_t i = 1; i < r.trace.size(); ++i) {
      max_steer = std::max(max_steer, std::abs(r.trace[i].steer));
      max_rate = std::max(max_rate, std::abs(r.trace[i].steer - r.trace[i - 1].steer) / cfg.dt);
    }
    EXPECT_LE(max_steer, p.max_steer + 1e-12) << name;
    EXPECT_LE(max_rate, p.max_steer_rate + 1e-9) << name;
    EXPECT_GT(max_rate, 0.5 * p.max_steer_rate) << name;  // a demanding test for every law
    hardest = std::max(hardest, max_rate);
  }
  EXPECT_GT(hardest, 0.95 * p.max_steer_rate);  // and at least one law was held by the limit
}

TEST(Controllers, SpeedKeepsLateralAccelerationWithinTheCap) {
  // Asked for 15 m/s on R = 8-10 m turns: the commanded speed follows the curvature cap (4 m/s^2).
  VehicleParams p;
  const ReferenceLine line = ReferenceLine::FromPolyline(Points(IntegrateProfile(BuiltinProfile("tight_course"), 1.0)));
  for (const std::string& name : TunableControllerNames()) {
    OfflineConfig cfg;
    cfg.actuator = {0.2, 0.1};
    cfg.speed = 15.0;
    cfg.keep_trace = true;
    auto c = MakeController(name, ControllerConfig{cfg.vehicle, cfg.actuator});
    const OfflineResult r = RunOffline(line, *c, cfg);
    ASSERT_TRUE(r.metrics.completed) << name;
    double worst = 0.0;
    for (const TracePoint& t : r.trace) worst = std::max(worst, t.v * t.v * std::abs(std::tan(t.steer)) / p.wheelbase);
    EXPECT_LE(worst, p.max_lat_accel * 1.1) << name;  // 10% for the tracking transients
    EXPECT_GT(worst, p.max_lat_accel * 0.8) << name;  // and the cap was what limited it
  }
}

TEST(Controllers, UnknownNamesAndGainsAreClearErrors) {
  try {
    MakeController("bang_bang", ControllerConfig{});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("unknown controller 'bang_bang' (known: ddpg"), std::string::npos);
  }
  try {
    MakeClassicController("pure_pursuit", ControllerConfig{}, {{"k_lookahaed", 1.0}});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("unknown gain 'k_lookahaed' (known: k_lookahead"), std::string::npos)
        << e.what();
  }
  EXPECT_THROW(MakeClassicController("mpc", ControllerConfig{}, {{"q_l", -1.0}}), InputError);
  EXPECT_THROW(MakeClassicController("lqr", ControllerConfig{}, {{"r", NAN}}), InputError);
}

TEST(LinearModel, DareSolutionSatisfiesTheEquation) {
  const LateralModel m = DiscreteLateralModel(15.0, 2.9, 0.2, 0.05, 0.05);
  Eigen::MatrixXd Q = Eigen::MatrixXd::Identity(3, 3), R = Eigen::MatrixXd::Constant(1, 1, 0.5), K;
  const Eigen::MatrixXd P = SolveDare(m.A, m.B, Q, R, &K);
  const Eigen::MatrixXd residual =
      m.A.transpose() * P * m.A - P -
      m.A.transpose() * P * m.B * (R + m.B.transpose() * P * m.B).inverse() * m.B.transpose() * P * m.A + Q;
  EXPECT_LT(residual.cwiseAbs().maxCoeff(), 1e-8);
  // Closed loop is stable.
  const Eigen::MatrixXd cl = m.A - m.B * K;
  EXPECT_LT(cl.eigenvalues().cwiseAbs().maxCoeff(), 1.0);
}

TEST(LinearModel, MatrixExpOfRotation) {
  Eigen::MatrixXd w(2, 2);
  w << 0, -1.3, 1.3, 0;
  const Eigen::MatrixXd e = MatrixExp(w);
  EXPECT_NEAR(e(0, 0), std::cos(1.3), 1e-12);
  EXPECT_NEAR(e(1, 0), std::sin(1.3), 1e-12);
}

// The steady turn the model predicts is where the dynamic plant settles with that steering held.
TEST(DynamicModel, SteadyTurnIsWhereThePlantSettles) {
  const VehicleParams veh;
  const TyreParams car;
  for (const double v : {10.0, 20.0}) {
    const double kappa = 0.01;
    const SteadyTurn turn = DynamicSteadyTurn(v, kappa, veh, car, false);
    VehicleModel plant(VehicleModel::Kind::kDynamic, veh, ActuatorParams{0.0, 0.0}, car);
    VehicleState s0;
    s0.v = v;
    s0.steer = turn.steer;
    plant.Reset(s0);
    for (int i = 0; i < 200; ++i) plant.Step(ControlAction{turn.steer, 0.0}, 0.05);
    EXPECT_NEAR(plant.state().yaw_rate, v * kappa, 0.01 * v * kappa) << v;
    EXPECT_NEAR(plant.state().lat_velocity, turn.z(2), 0.02 * std::abs(turn.z(2))) << v;
    EXPECT_LT(turn.z(2), 0.0) << "the rear axle slides outwards";
    EXPECT_GT(turn.steer, std::atan(veh.wheelbase * kappa)) << "understeer: more than the kinematic angle";
  }
}

// The discrete model and the pose prediction follow the plant through a steering step.
TEST(DynamicModel, DiscreteModelAndPredictionFollowThePlantThroughASteeringStep) {
  const VehicleParams veh;
  const TyreParams car;
  const ActuatorParams act{0.2, 0.1};
  const double v = 20.0, dt = 0.05, u = 0.02;
  VehicleModel plant(VehicleModel::Kind::kDynamic, veh, act, car);
  VehicleState s0;
  s0.v = v;
  plant.Reset(s0);
  const LateralModel m = DiscreteDynamicModel(v, veh, car, act.lag, dt);
  ASSERT_EQ(m.A.rows(), 5);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(5);
  // The model has no transport delay: its input is the command as it reaches the wheel.
  for (int k = 0; k < 30; ++k) {
    plant.Step(ControlAction{u, 0.0}, dt);
    if (k >= 2) x = m.A * x + m.B * u;
  }
  const VehicleState p = plant.state();
  EXPECT_NEAR(x(0), p.y, 0.03 * std::abs(p.y));
  EXPECT_NEAR(x(1), p.theta, 0.02 * std::abs(p.theta));
  EXPECT_NEAR(x(2), p.lat_velocity, 0.03 * std::abs(p.lat_velocity));
  EXPECT_NEAR(x(3), p.yaw_rate, 0.02 * std::abs(p.yaw_rate));
  // From that state, 1 s ahead with the command held, the prediction lands where the plant does.
  TrackingState ts;
  ts.t = p.t;
  ts.v = p.v;
  ts.v_lat = p.lat_velocity;
  ts.yaw_rate = p.yaw_rate;
  SteeringActuator a(act, veh);
  a.Reset(p.steer);
  a.Command(p.t, u);
  const PredictedPose pose = PredictDynamicPose(ts, veh, car, 1.0, a);
  for (int k = 0; k < 20; ++k) plant.Step(ControlAction{u, 0.0}, dt);
  const VehicleState& q = plant.state();
  const double c = std::cos(p.theta), s = std::sin(p.theta);
  const double fx = (q.x - p.x) * c + (q.y - p.y) * s, fy = -(q.x - p.x) * s + (q.y - p.y) * c;
  EXPECT_NEAR(pose.x, fx, 0.01);
  EXPECT_NEAR(pose.y, fy, 0.01);
  EXPECT_NEAR(pose.theta, q.theta - p.theta, 1e-3);
  EXPECT_NEAR(pose.yaw_rate, q.yaw_rate, 0.01 * std::abs(q.yaw_rate));
}

TEST(QpAdmm, MatchesTheAnalyticBoxSolution) {
  // min (z0 - 3)^2 + (z1 + 1)^2 + (z0 - z1)^2 subject to 0 <= z0 <= 1, -5 <= z1 <= 5, -1 <= z0 - z1 <= 1.
  Eigen::MatrixXd P(2, 2);
  P << 4, -2, -2, 4;
  Eigen::VectorXd q(2);
  q << -6, 2;
  Eigen::MatrixXd A(3, 2);
  A << 1, 0, 0, 1, 1, -1;
  Eigen::VectorXd lo(3), hi(3);
  lo << 0, -5, -1;
  hi << 1, 5, 1;
  const QpResult r = SolveQpAdmm(P, q, A, lo, hi, Eigen::VectorXd());
  ASSERT_TRUE(r.converged);
  // With z0 = 1 active: minimise (z1 + 1)^2 + (1 - z1)^2 -> z1 = 0, and |z0 - z1| = 1 holds.
  EXPECT_NEAR(r.z(0), 1.0, 1e-5);
  EXPECT_NEAR(r.z(1), 0.0, 1e-5);
}

TEST(Longitudinal, KeepsAGapBehindASlowerLeader) {
  // 1-D: ego at 20 m/s closing on a leader at 10 m/s, 60 m ahead; the shared law must not collide.
  VehicleParams p;
  TrackingState s;
  s.v = 20.0;
  s.v_ref = 25.0;
  double gap = 60.0, min_gap = gap;
  for (int k = 0; k < 600; ++k) {
    s.leader_gap = gap;
    s.leader_speed = 10.0;
    const double a = LongitudinalAccel(s, p, LongitudinalGains());
    s.v = std::max(0.0, s.v + a * 0.05);
    gap += (10.0 - s.v) * 0.05;
    min_gap = std::min(min_gap, gap);
  }
  EXPECT_GT(min_gap, 2.0);
  EXPECT_NEAR(s.v, 10.0, 0.2);
  EXPECT_GT(gap, 10.0);  // about the time headway's worth
}

}  // namespace
}  // namespace ft
