#pragma once
// Learned steering on the tracking state. The policy sees the Frenet or the Cartesian observation
// (observation.h) and outputs a in [-1, 1]: the steering command is a base command plus a residual of a
// times a range, clamped (action_map.h): the curvature feed-forward of the road just ahead plus a *
// kResidualSteer (a residual on geometry the reference already knows), or for ddpg_mpc mpc_dynamic's.
// Speed stays with the shared longitudinal law (curvature cap, gap keeping), as for every controller.

#include <Eigen/Core>

#include <memory>
#include <optional>
#include <string>

#include "policy/control/longitudinal.h"
#include "policy/control/tracking_state.h"
#include "policy/learned/action_map.h"
#include "policy/learned/observation.h"
#include "policy/learning/ddpg.h"
#include "policy/learning/ppo.h"

namespace ft {

/// The steering residual's range, rad: a small range keeps exploration and corrections smooth.
constexpr double kResidualSteer = 0.15;
/// s: the feed-forward reads the curvature this far ahead in time (the nominal actuator's delay + lag).
constexpr double kFeedForwardLead = 0.3;

/// The action -> command mapping shared by training and driving.
ControlAction MapLearnedAction(float a, const TrackingState& s, const VehicleParams& vehicle);

class LearnedController final : public Controller {
 public:
  /// `name` a learned controller of the registry (ddpg, td3, ppo, ddpg_cartesian, ...); `policy` a checkpoint written by
  /// `frenettrack train`; `told` and `car` what the base (an MPC) assumes of the actuator and the car.
  /// @throws InputError when the file does not hold that kind of policy, or one trained on another base.
  LearnedController(const std::string& name, const std::string& policy, const VehicleParams& vehicle,
                    const ActuatorParams& told = {}, const TyreParams& car = {});
  std::string name() const override { return name_; }
  void Reset() override { map_->Reset(); }
  ControlAction Act(const TrackingState& state) override;
  /// The policy's raw action a in [-1, 1] for an observation of its kind (before MapLearnedAction).
  float ActOnObservation(const Eigen::VectorXd& obs);
  ObservationKind observation() const { return obs_kind_; }
  ResidualBase base() const { return map_->base(); }

 private:
  std::string name_;
  ObservationKind obs_kind_;
  std::optional<LearnedActionMap> map_;  ///< made once the policy is read (it holds the residual's range)
  std::unique_ptr<Ddpg> ddpg_;
  std::unique_ptr<Ppo> ppo_;
  Eigen::VectorXd obs_;
};

/// The learned controllers' steering without what they learnt: the curvature feed-forward with a zero
/// residual (MapLearnedAction(0)), so that eval measures what the residual is worth.
class FeedforwardController final : public Controller {
 public:
  explicit FeedforwardController(const VehicleParams& vehicle) : vehicle_(vehicle) {}
  std::string name() const override { return "feedforward"; }
  ControlAction Act(const TrackingState& state) override { return MapLearnedAction(0.0f, state, vehicle_); }

 private:
  VehicleParams vehicle_;
};

/// ddpg_mpc's base without what it learnt: mpc_dynamic built for the actuator estimated on line, a zero
/// residual (also a controller of its own: the MPC that adapts to the actuator).
class MpcAdaptiveController final : public Controller {
 public:
  MpcAdaptiveController(const VehicleParams& vehicle, const ActuatorParams& told, const TyreParams& car)
      : map_({ResidualBase::kMpcDynamic}, vehicle, told, car) {}
  std::string name() const override { return "mpc_adaptive"; }
  void Reset() override { map_.Reset(); }
  ControlAction Act(const TrackingState& state) override { return map_.Map(0.0f, state); }

 private:
  LearnedActionMap map_;
};

/// The observation and algorithm of a learned controller, as registered (controller_registry.h).
ObservationKind ObservationFor(const std::string& name);
bool IsPpo(const std::string& name);
/// What the action of learned controller `name` is a residual on.
ResidualBase ResidualBaseFor(const std::string& name);
/// What the actions of learned controller `name` trained with `config` mean.
ResidualAction ResidualActionFor(const std::string& name, const DdpgConfig& config);

}  // namespace ft
