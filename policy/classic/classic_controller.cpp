#include "policy/classic/classic_controller.h"

#include <algorithm>
#include <cmath>

#include "policy/common/errors.h"

namespace ft {

double LongitudinalAccel(const TrackingState& s, const VehicleParams& vehicle, const LongitudinalGains& g) {
  // Feed-forward of the previewed speed cap's slope, so the speed follows a braking ramp without lag.
  const double slope = (s.preview[1].v_ref - s.preview[0].v_ref) / std::max(s.preview_step, 1e-3);
  double a = g.k_speed * (s.v_ref - s.v) + std::min(0.0, slope) * s.v;
  if (std::isfinite(s.leader_gap)) {
    const double dv = s.v - s.leader_speed;
    const double desired = g.min_gap + std::max(0.0, s.v * g.time_headway +
                                                         s.v * dv / (2.0 * std::sqrt(vehicle.max_accel * g.comfort_decel)));
    const double gap = std::max(s.leader_gap, 0.1);
    a = std::min(a, vehicle.max_accel * (1.0 - (desired / gap) * (desired / gap)));
  }
  return std::clamp(a, -vehicle.max_decel, vehicle.max_accel);
}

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
