#include "policy/classic/lqr.h"

#include <algorithm>
#include <cmath>

#include "policy/classic/dynamic_model.h"
#include "policy/classic/linear_model.h"

namespace ft {

Lqr::Lqr(const ControllerConfig& config, const LqrGains& gains, ErrorModel model)
    : ClassicController(config), gains_(gains), model_(model) {}

const Eigen::RowVectorXd& Lqr::Gain(double v, double dt) {
  const double bin = 0.25;
  const long key = std::lround(std::max(v, 0.5) / bin) * 1000 + std::lround(dt * 1000.0);
  auto it = cache_.find(key);
  if (it != cache_.end()) return it->second;
  const double vb = std::max(0.5, static_cast<double>(std::lround(std::max(v, 0.5) / bin)) * bin);
  const double lag = config().actuator.lag;
  // Kinematic: linearised about straight driving, the feed-forward carries the curvature. Dynamic: the
  // deviation model is the same for every curvature.
  const LateralModel m = PlansDynamic(model_, config().car)
                             ? DiscreteDynamicModel(vb, config().vehicle, config().car, lag, dt)
                             : DiscreteLateralModel(vb, config().vehicle.wheelbase, lag, 0.0, dt);
  Eigen::MatrixXd Q = Eigen::MatrixXd::Zero(m.A.rows(), m.A.rows());
  Q(0, 0) = gains_.q_l;
  Q(1, 1) = gains_.q_heading;  // dynamic: [e, e2, vyr, r]: the rates are left free
  if (m.has_steer_state) Q(m.A.rows() - 1, m.A.rows() - 1) = gains_.q_steer;
  Eigen::MatrixXd K;
  SolveDare(m.A, m.B, Q, Eigen::MatrixXd::Constant(1, 1, gains_.r), &K);
  return cache_.emplace(key, K.row(0)).first->second;
}

double Lqr::Steer(const TrackingState& state) {
  const double L = config().vehicle.wheelbase;
  const double delay = config().actuator.delay;
  const bool dynamic = PlansDynamic(model_, config().car);
  const PredictedPose pose = dynamic ? PredictDynamic(state, delay) : Predict(state, delay);
  const LocalReference ref(state);
  const LocalErrors e = ref.Project(pose.x, pose.y, pose.theta, state.v * delay);
  const Eigen::RowVectorXd& K = Gain(state.v, state.dt);
  Eigen::VectorXd x(K.size());
  if (dynamic) {
    const bool steer_state = K.size() == 5;
    const SteadyTurn turn = DynamicSteadyTurn(state.v, e.kappa, config().vehicle, config().car, steer_state);
    x = DynamicState(e, pose, steer_state) - turn.z;
    return turn.steer - K.dot(x);
  }
  const double ff = std::atan(L * e.kappa);
  x(0) = e.l;
  x(1) = e.dtheta;
  if (K.size() == 3) x(2) = pose.steer - ff;
  return ff - K.dot(x);
}

}  // namespace ft
