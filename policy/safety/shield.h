#pragma once
// The safety shield: it watches a controller's commands and hands control to a fallback when a command
// would take the car out of its lane or too close to its leader.
//
// Each step it predicts the next `horizon` s on the vehicle model (the dynamic bicycle with linear tyres on
// the dynamic plant, the kinematic one otherwise) through the steering actuator as estimated on line
// (ActuatorEstimate): for the first `hold` s the controller's command held relative to the road (the
// command plus the change in the curvature feed-forward along the predicted path, so that a command that
// tracks the road is not taken for one that leaves it at a curve's start), then a recovery (pure pursuit at
// least 0.6 s and twice the wheel's delay and lag ahead). The command is safe when the recovery still keeps the car's body (rear and front axle,
// half its width) inside the lane's edge less `margin`: a feedback controller changes its command every
// step, so holding one for the whole horizon would condemn nearly every command at speed. Otherwise, or
// when the body is already outside, the fallback drives (both pedals and wheel) until the controller's
// commands have been predicted safe for `return_after` s. The fallback is built for
// the estimated actuator: a model-based controller told the wrong actuator leaves the road as readily as
// the learned one; until the estimate is identified the recovery steers instead, with a long lookahead.
// Independently, when the time to collision with the leader falls under `ttc`, the acceleration is capped by
// the deceleration that matches the leader's speed before the standstill gap.

#include <deque>
#include <functional>
#include <memory>
#include <string>

#include "policy/control/actuator_estimate.h"
#include "policy/control/tracking_state.h"

namespace ft {

struct ShieldParams {
  double horizon = 2.0;       ///< s predicted ahead
  double hold = 0.1;          ///< s of it with the controller's command held (relative to the road), then a recovery
  double margin = 0.0;        ///< m inside the lane's edge the body must stay (negative: beyond it)
  double return_after = 1.0;  ///< s of safe predictions before control returns to the controller
  double ttc = 2.0;           ///< s: below this time to collision the acceleration is capped
  double min_gap = 2.0;       ///< m, the standstill gap the braking cap aims at
  /// The fallback controller (a classic one); "" = mpc_dynamic on the dynamic plant, mpc on the kinematic one.
  std::string fallback;
};

/// Makes the fallback controller for the actuator it is to assume.
using FallbackFactory = std::function<std::unique_ptr<Controller>(const ActuatorParams&)>;

class SafetyShield {
 public:
  /// `actuator`: what the controllers were told (the estimate's prior); `car`: the tyres the prediction uses
  /// on the dynamic plant (`dynamic`).
  SafetyShield(const ShieldParams& params, const VehicleParams& vehicle, const ActuatorParams& actuator,
               const TyreParams& car, bool dynamic, FallbackFactory make_fallback);

  /// Before each episode: the controller drives, the counts restart.
  void Reset();
  /// The command to send in `state`, given the controller's.
  ControlAction Filter(const TrackingState& state, const ControlAction& command);

  long interventions() const { return interventions_; }  ///< times control passed to the fallback or brakes
  long steps() const { return steps_; }
  long fallback_steps() const { return fallback_steps_; }  ///< steps the shield changed the command
  double time_share() const { return steps_ ? static_cast<double>(fallback_steps_) / static_cast<double>(steps_) : 0.0; }
  bool active() const { return active_; }
  const ActuatorParams& actuator_estimate() const { return estimate_.estimate(); }
  /// s until the predicted body first crosses the lane's edge with `steer` commanded now; infinity when it
  /// stays inside over the horizon, 0 when it is already outside.
  double TimeToLeaveLane(const TrackingState& state, double steer) const;

 private:
  /// The recovery's steering command at `ds` m along `ref`, from the Frenet errors, the rear axle's lateral
  /// velocity and the speed: pure pursuit at least `min_lookahead_time` s (and twice the estimated wheel's
  /// delay and lag) ahead, plus the feed-forward.
  double Recovery(const class LocalReference& ref, double ds, double e, double psi, double vyr, double v,
                  double min_lookahead_time) const;
  /// The steering that holds the curvature `kappa` at speed v (the model's steady turn).
  double FeedForward(double v, double kappa) const;

  ShieldParams params_;
  VehicleParams vehicle_;
  TyreParams car_;
  bool dynamic_;
  FallbackFactory make_fallback_;
  ActuatorEstimate estimate_;
  std::unique_ptr<Controller> fallback_;
  ActuatorParams fallback_actuator_;
  struct Sent {
    double t, steer;
  };
  std::deque<Sent> sent_;  // the steering commands of the last second: in flight in the actuator
  bool active_ = false;
  double safe_s_ = 0.0;
  bool braking_ = false;
  long interventions_ = 0, steps_ = 0, fallback_steps_ = 0;
};

}  // namespace ft
