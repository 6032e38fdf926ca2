#include "policy/control/steering_actuator.h"

#include <algorithm>
#include <cmath>

namespace ft {

SteeringActuator::SteeringActuator(const ActuatorParams& actuator, const VehicleParams& vehicle)
    : actuator_(actuator), max_steer_(vehicle.max_steer), max_rate_(vehicle.max_steer_rate) {}

void SteeringActuator::Reset(double angle) {
  angle_ = std::clamp(angle, -max_steer_, max_steer_);
  commands_.clear();
  commands_.emplace_back(-1e300, angle_);
}

void SteeringActuator::Command(double t, double u) {
  // Only the command in force at t - delay and those after it can still matter.
  const double when = t - actuator_.delay + 1e-9;
  while (commands_.size() > 1 && commands_[1].first <= when) commands_.pop_front();
  commands_.emplace_back(t, std::clamp(u, -max_steer_, max_steer_));
}

double SteeringActuator::Delayed(double t) const {
  // The newest command sent at or before t - delay (the tiny epsilon absorbs sub-step rounding).
  const double when = t - actuator_.delay + 1e-9;
  double value = commands_.front().second;
  for (const auto& [sent, u] : commands_) {
    if (sent > when) break;
    value = u;
  }
  return value;
}

double SteeringActuator::Advance(double t, double dt) {
  // Commands older than the one in force can go.
  const double when = t - actuator_.delay + 1e-9;
  while (commands_.size() > 1 && commands_[1].first <= when) commands_.pop_front();
  const double target = Delayed(t);
  double next = actuator_.lag > 0 ? target + (angle_ - target) * std::exp(-dt / actuator_.lag) : target;
  next = std::clamp(next, angle_ - max_rate_ * dt, angle_ + max_rate_ * dt);
  angle_ = std::clamp(next, -max_steer_, max_steer_);
  return angle_;
}

}  // namespace ft
