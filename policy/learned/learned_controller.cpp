#include "policy/learned/learned_controller.h"

#include <algorithm>
#include <cmath>

#include "common/errors.h"
#include "policy/controller_registry.h"

namespace ft {

ObservationKind ObservationFor(const std::string& name) { return ControllerRegistry::Global().Get(name).observation; }

bool IsPpo(const std::string& name) { return ControllerRegistry::Global().Get(name).algorithm == "ppo"; }

ResidualBase ResidualBaseFor(const std::string& name) { return ControllerRegistry::Global().Get(name).residual_base; }

ResidualAction ResidualActionFor(const std::string& name, const DdpgConfig& config) {
  return {ResidualBaseFor(name), IsPpo(name) ? 0.0 : config.residual_range};
}

ControlAction MapLearnedAction(float a, const TrackingState& s, const VehicleParams& vehicle) {
  // Feed-forward from the curvature where the rear axle will be when the command takes effect (the nominal
  // actuator's delay plus lag ahead): one wheelbase ahead instead led by 3 m at walking pace, more than the
  // residual can take back in a tight junction turn, and by 0.1 s at 20 m/s.
  const int i = std::clamp(static_cast<int>(std::lround(s.v * kFeedForwardLead / std::max(s.preview_step, 1e-3))), 0,
                           kPreviewPoints - 1);
  const double ff = std::atan(vehicle.wheelbase * s.preview[static_cast<size_t>(i)].kappa);
  ControlAction c;
  c.steer = std::clamp(ff + static_cast<double>(std::clamp(a, -1.0f, 1.0f)) * kResidualSteer, -vehicle.max_steer,
                       vehicle.max_steer);
  c.accel = LongitudinalAccel(s, vehicle, LongitudinalGains());
  return c;
}

LearnedController::LearnedController(const std::string& name, const std::string& policy, const VehicleParams& vehicle,
                                     const ActuatorParams& told, const TyreParams& car)
    : name_(name), obs_kind_(ObservationFor(name)) {
  const int obs = ObservationSize(obs_kind_);
  ResidualAction action{ResidualBaseFor(name)};
  if (IsPpo(name)) {
    ppo_ = Ppo::FromCheckpoint(policy, obs, 1);
  } else {
    ddpg_ = Ddpg::FromCheckpoint(policy, obs, 1, ControllerRegistry::Global().Get(name).algorithm);
    const std::string want = ResidualBaseName(action.base), held = ddpg_->base().empty() ? "feedforward" : ddpg_->base();
    if (held != want) {
      throw InputError(policy + ": a policy trained as a residual on " + held + ", expected one on " + want +
                       " for " + name + " (pick the controller it was trained as)");
    }
    action.range = ddpg_->config().residual_range;
  }
  map_.emplace(action, vehicle, told, car);
}

ControlAction LearnedController::Act(const TrackingState& state) {
  BuildObservation(obs_kind_, state, &obs_);
  return map_->Map(ActOnObservation(obs_), state);
}

float LearnedController::ActOnObservation(const Eigen::VectorXd& obs) {
  if (obs.size() != ObservationSize(obs_kind_)) {
    throw InputError(name_ + ": expected an observation of " + std::to_string(ObservationSize(obs_kind_)) +
                     " values, got " + std::to_string(obs.size()));
  }
  return (ppo_ ? ppo_->Act(obs) : ddpg_->Act(obs, false))(0);
}

}  // namespace ft
