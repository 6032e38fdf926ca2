#include "policy/classic/classic_controller.h"

#include <algorithm>
#include <cmath>

#include "common/errors.h"
#include "policy/classic/dynamic_model.h"

namespace ft {

ClassicController::ClassicController(const ControllerConfig& config)
    : config_(config), model_(config.actuator, config.vehicle) {}

void ClassicController::Reset() { started_ = false; }

void ClassicController::SetGain(const std::string& name, double value) {
  std::string known;
  for (const GainRef& g : Gains()) {
    if (name == g.name) {
      if (!(value > 0.0) || !std::isfinite(value)) {
        throw InputError("controller " + this->name() + ": gain " + name + ": expected a positive number, got " +
                         std::to_string(value));
      }
      *g.value = value;
      return;
    }
    known += (known.empty() ? "" : ", ") + std::string(g.name);
  }
  throw InputError("controller " + this->name() + ": unknown gain '" + name + "' (known: " + known + ")");
}

PredictedPose ClassicController::Predict(const TrackingState& state, double horizon) const {
  return PredictPose(state, config_.vehicle, horizon, model_);
}

PredictedPose ClassicController::PredictDynamic(const TrackingState& state, double horizon) const {
  return PredictDynamicPose(state, config_.vehicle, config_.car, horizon, model_);
}

ControlAction ClassicController::Act(const TrackingState& state) {
  if (!started_) {
    model_.Reset(state.steer);
    started_ = true;
  }
  model_.SetAngle(state.steer);
  ControlAction action;
  action.steer = std::clamp(Steer(state), -config_.vehicle.max_steer, config_.vehicle.max_steer);
  action.accel = LongitudinalAccel(state, config_.vehicle, longitudinal_);
  model_.Command(state.t, action.steer);
  return action;
}

}  // namespace ft
