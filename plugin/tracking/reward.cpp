#include "plugin/tracking/reward.h"

#include <algorithm>
#include <cmath>

namespace ft {

double Reward(const RewardWeights& w, const RewardInputs& in) {
  double r = -w.l * std::abs(in.l) - w.l_dot * std::abs(in.l_dot) - w.l_ddot * std::abs(in.l_ddot) -
             w.heading * std::abs(in.dtheta);
  if (in.v_ref > 0.1 && in.dt > 0) r += w.progress * std::clamp(in.ds / (in.v_ref * in.dt), -1.0, 1.5);
  r -= w.steer_rate * std::abs(in.steer_rate) + w.jerk * std::abs(in.lat_jerk);
  if (in.collision) r -= w.collision;
  if (in.off_road) r -= w.off_road;
  return r;
}

}  // namespace ft
