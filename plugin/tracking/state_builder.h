#pragma once
// Fills a TrackingState from the vehicle's state and the reference: Frenet errors at the rear and front
// axles (warm-started matching), the preview ahead in the vehicle frame, and the speed cap from the
// curvature ahead. The one place where geometry meets the controllers' contract.

#include "plugin/geometry/frenet.h"
#include "plugin/geometry/path_matcher.h"
#include "plugin/tracking/speed_profile.h"
#include "plugin/vehicle/vehicle_model.h"
#include "policy/control/tracking_state.h"

namespace ft {

class StateBuilder {
 public:
  /// Keeps references to `line`; it must outlive the builder.
  StateBuilder(const ReferenceLine& line, const VehicleParams& vehicle, double comfort_decel = 2.0);

  /// Forgets the last match; `s_hint` (m) is where the vehicle starts, when known, so the first match on a
  /// route that passes a spot twice (a second lap, an overpass) takes the right occurrence.
  void Reset(double s_hint = NAN);
  /// `prev` is the last action sent; leader_gap is +inf without a leader.
  TrackingState Build(const VehicleState& vs, double v_target, double dt, const ControlAction& prev,
                      double leader_gap = std::numeric_limits<double>::infinity(), double leader_speed = 0.0);
  /// The rear axle's full Frenet state from the last Build().
  const FrenetState& rear_frenet() const { return rear_; }
  const ReferenceLine& line() const { return *line_; }

 private:
  const ReferenceLine* line_;
  PathMatcher matcher_;
  VehicleParams vehicle_;
  SpeedProfile profile_;
  double hint_rear_ = NAN, hint_front_ = NAN;
  FrenetState rear_;
  // The last four steering commands (newest first) and the last road-wheel angle; empty after Reset.
  std::array<double, 4> cmds_{};
  double last_steer_ = 0.0;
  bool fresh_ = true;
};

}  // namespace ft
