#include "policy/learning/environment.h"

#include <algorithm>
#include <cmath>

#include "policy/learning/components.h"

namespace ft {

Eigen::VectorXd PointMassLane::Reset(std::uint64_t seed) {
  Rng rng(seed);
  y_ = 2.0 * rng.Uniform() - 1.0;
  v_ = 0.5 * (2.0 * rng.Uniform() - 1.0);
  t_ = 0;
  return Eigen::Vector2d(y_, v_);
}

EnvStep PointMassLane::Step(const Eigen::VectorXf& action) {
  const double u = std::clamp(static_cast<double>(action(0)), -1.0, 1.0);
  const double dt = 0.1, a = 2.0 * u;
  y_ += v_ * dt + 0.5 * a * dt * dt;
  v_ += a * dt;
  ++t_;
  EnvStep s;
  s.obs = Eigen::Vector2d(y_, v_);
  s.reward = -std::abs(y_) - 0.1 * std::abs(v_) - 0.05 * u * u;
  if (std::abs(y_) > 3.0) {
    s.terminated = true;
    s.reward -= 10.0;
  } else if (t_ >= 100) {
    s.truncated = true;
  }
  return s;
}

}  // namespace ft
