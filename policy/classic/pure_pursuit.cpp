#include "policy/classic/pure_pursuit.h"

#include <algorithm>
#include <cmath>

namespace ft {

double PurePursuit::Steer(const TrackingState& state) {
  const double horizon = config().actuator.delay + gains_.lag_preview * config().actuator.lag;
  const PredictedPose pose = Predict(state, horizon);
  const LocalReference ref(state);
  const LocalErrors at = ref.Project(pose.x, pose.y, pose.theta, state.v * horizon);
  const double ld = gains_.k_lookahead * state.v + gains_.min_lookahead;
  // Find ds ahead of the foot point whose reference point lies at distance ld (secant on the distance).
  const auto dist = [&](double ds) {
    const LocalPoint p = ref.At(ds);
    return std::hypot(p.x - pose.x, p.y - pose.y) - ld;
  };
  double a = at.ds, b = at.ds + ld;
  double fa = dist(a), fb = dist(b);
  for (int it = 0; it < 20 && std::abs(fb) > 1e-6; ++it) {
    const double next = std::abs(fb - fa) > 1e-12 ? b - fb * (b - a) / (fb - fa) : b + 0.5;
    a = b;
    fa = fb;
    b = std::max(at.ds, next);
    fb = dist(b);
  }
  const LocalPoint target = ref.At(b);
  const double dx = target.x - pose.x, dy = target.y - pose.y;
  const double alpha = std::atan2(dy, dx) - pose.theta;
  const double d = std::max(std::hypot(dx, dy), 1e-3);
  return std::atan(2.0 * config().vehicle.wheelbase * std::sin(alpha) / d);
}

}  // namespace ft
