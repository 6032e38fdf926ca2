#pragma once
// What a learned controller's action a in [-1, 1] means: a steering residual of a * range on a base
// command. The base is the curvature feed-forward (MapLearnedAction) or mpc_dynamic, the MPC on the
// dynamic-bicycle model, built for the actuator estimated on line (actuator_estimate.h) and the car the
// dynamic-model controllers are told of: residual learning, where the policy learns only what the model
// leaves out. Training and driving share this mapping, so what was learnt is what drives.

#include <memory>
#include <string>

#include "policy/classic/classic_controller.h"
#include "policy/control/actuator_estimate.h"
#include "policy/control/tracking_state.h"

namespace ft {

enum class ResidualBase { kFeedForward, kMpcDynamic };

/// "feedforward" or "mpc_dynamic" (the name a policy file stores; "" is the feed-forward).
std::string ResidualBaseName(ResidualBase base);
/// rad of steering for a = 1 by default: the feed-forward knows only the geometry, the MPC nearly everything.
double ResidualRange(ResidualBase base);

/// What an action means: its base and the residual's range (rad for a = 1; 0 = the base's default).
struct ResidualAction {
  ResidualBase base = ResidualBase::kFeedForward;
  double range = 0.0;
  double Range() const { return range > 0.0 ? range : ResidualRange(base); }
};

class LearnedActionMap {
 public:
  /// `told`: the actuator the controllers are told of (the estimate's prior); `car`: the dynamic model's car.
  LearnedActionMap(ResidualAction action, const VehicleParams& vehicle, const ActuatorParams& told = {},
                   const TyreParams& car = {});
  LearnedActionMap(LearnedActionMap&&) noexcept;
  LearnedActionMap& operator=(LearnedActionMap&&) noexcept;
  ~LearnedActionMap();
  /// Before each episode.
  void Reset();
  /// The command for action `a` in state `s`; once per control step, in order (the MPC keeps its history).
  ControlAction Map(float a, const TrackingState& s);
  ResidualBase base() const { return action_.base; }

 private:
  ResidualAction action_;
  VehicleParams vehicle_;
  ActuatorParams told_, built_for_;
  TyreParams car_;
  std::unique_ptr<ClassicController> mpc_;
  std::unique_ptr<ActuatorEstimate> estimate_;
};

}  // namespace ft
