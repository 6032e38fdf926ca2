#include "policy/classic/stanley.h"

#include <cmath>

namespace ft {

double Stanley::Steer(const TrackingState& state) {
  const double L = config().vehicle.wheelbase;
  const double horizon = config().actuator.delay + gains_.lag_preview * config().actuator.lag;
  const PredictedPose pose = Predict(state, horizon);
  const LocalReference ref(state);
  const double fx = pose.x + L * std::cos(pose.theta), fy = pose.y + L * std::sin(pose.theta);
  const LocalErrors e = ref.Project(fx, fy, pose.theta, state.v * horizon + L);
  const double v = std::max(state.v, 0.0);
  const double yaw_rate = v * std::tan(pose.steer) / L;
  // No curvature feed-forward: on an arc the front-axle heading error alone equals the steering needed.
  const double raw = -e.dtheta - std::atan(gains_.k * e.l / (gains_.k_soft + v)) +
                     gains_.k_yaw * (v * e.kappa - yaw_rate);
  return raw + gains_.k_steer * (state.prev_steer_cmd - raw);
}

}  // namespace ft
