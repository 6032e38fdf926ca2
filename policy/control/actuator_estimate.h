#pragma once
// The steering actuator's lag and delay, estimated on line from the commands sent and the road-wheel angles
// measured: output error over the last few seconds, on a grid of lags and delays, through the same
// SteeringActuator model as the plant's. Used by the safety shield, whose fallback and predictions must
// hold for the actuator the car has, not only for the one the controllers were told of.

#include <deque>

#include "policy/control/tracking_state.h"

namespace ft {

class ActuatorEstimate {
 public:
  /// `prior`: the estimate until the steering has moved enough to tell (and after a Reset).
  ActuatorEstimate(const ActuatorParams& prior, const VehicleParams& vehicle);

  void Reset();
  /// One control step: the angle measured at time `t` and the command sent then (after the measurement).
  void Add(double t, double angle, double command);
  const ActuatorParams& estimate() const { return estimate_; }
  /// Whether the estimate came from the data (else it is the prior).
  bool identified() const { return identified_; }

 private:
  void Fit();
  /// Sum of squared angle errors of `candidate` replaying the window's commands.
  double Cost(const ActuatorParams& candidate) const;

  struct Sample {
    double t, angle, command;
  };
  ActuatorParams prior_, estimate_;
  VehicleParams vehicle_;
  std::deque<Sample> window_;
  long since_fit_ = 0;
  bool identified_ = false;
};

}  // namespace ft
