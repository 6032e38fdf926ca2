#include "policy/control/longitudinal.h"

#include <algorithm>
#include <cmath>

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

}  // namespace ft
