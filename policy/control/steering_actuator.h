#pragma once
// Steering actuator: transport delay, then first-order lag, within rate and angle limits. The plant in
// plugin/vehicle and the model-based controllers' predictions share this one implementation.
//   delta_cmd(t) = u(t - delay)                        (u: the command sent, held between sends)
//   d delta / dt = clamp((delta_cmd - delta) / lag, -max_rate, max_rate),  |delta| <= max_steer
// With lag = 0 the angle moves to the command as fast as the rate limit allows.

#include <deque>
#include <utility>

#include "policy/control/tracking_state.h"

namespace ft {

class SteeringActuator {
 public:
  SteeringActuator(const ActuatorParams& actuator, const VehicleParams& vehicle);

  void Reset(double angle);
  /// Sends command `u` (rad) at time `t` (s); times must not decrease.
  void Command(double t, double u);
  /// Advances the angle from time t to t + dt (dt small: the vehicle model's sub-step) and returns it.
  double Advance(double t, double dt);
  double angle() const { return angle_; }
  /// Sets the angle (e.g. to a measured one) keeping the commands in flight.
  void SetAngle(double angle) { angle_ = angle; }
  const ActuatorParams& params() const { return actuator_; }

 private:
  double Delayed(double t) const;

  ActuatorParams actuator_;
  double max_steer_, max_rate_;
  double angle_ = 0.0;
  std::deque<std::pair<double, double>> commands_;  // (time sent, value), oldest first
};

}  // namespace ft
