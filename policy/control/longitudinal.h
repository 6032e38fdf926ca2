#pragma once
// The one longitudinal law every controller uses, classic and learned alike: speed tracking towards
// TrackingState::v_ref (with the previewed cap's slope fed forward) and IDM-style gap keeping to a leader.

#include "policy/control/tracking_state.h"

namespace ft {

/// Longitudinal gains. Speed: a = k_speed (v_ref - v); gap: IDM interaction term.
struct LongitudinalGains {
  double k_speed = 1.0;        ///< 1/s
  double min_gap = 2.0;        ///< m, standstill gap
  double time_headway = 1.5;   ///< s
  double comfort_decel = 2.0;  ///< m/s^2
};

double LongitudinalAccel(const TrackingState& s, const VehicleParams& vehicle, const LongitudinalGains& gains);

}  // namespace ft
