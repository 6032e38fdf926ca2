#pragma once
// The fastest speed at each s of a reference that keeps lateral acceleration v^2 |kappa| within a limit,
// both there and, braking at `decel`, at every point ahead: v(s) = min over d >= 0 of
// sqrt(a_lat / |kappa(s + d)| + 2 decel d). Built once per reference, looked up in O(1).
// With a curvature-rate limit c (1/(m s)), the speed also stays below c / |dkappa/ds| there, so the steering
// can follow where the curvature changes quickly (tight corners eased into real nets' junctions).

#include <vector>

#include "plugin/geometry/reference_line.h"

namespace ft {

class SpeedProfile {
 public:
  SpeedProfile() = default;
  /// `max_lat_accel`, `decel` in m/s^2; sampled every `step` m.
  SpeedProfile(const ReferenceLine& line, double max_lat_accel, double decel, double step = 1.0,
               double max_curvature_rate = 0.0);
  /// m/s at s (wrapped on closed lines; beyond open ends, the end's value).
  double At(double s) const;

 private:
  std::vector<double> v_;
  double step_ = 1.0;
  double length_ = 0.0;
  bool closed_ = false;
};

}  // namespace ft
