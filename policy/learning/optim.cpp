#include "policy/learning/optim.h"

#include <cmath>

#include "common/errors.h"

namespace ft {

Optimizer::Optimizer(const OptimizerConfig& config, Eigen::Index size)
    : config_(config), m_(Eigen::VectorXf::Zero(size)), v_(Eigen::VectorXf::Zero(size)) {
  if (config.kind != "adam" && config.kind != "sgd") {
    throw InputError("optimizer: expected adam or sgd, got '" + config.kind + "'");
  }
}

void Optimizer::Step(Eigen::VectorXf& params, Eigen::VectorXf& grad) {
  if (config_.weight_decay > 0) grad += static_cast<float>(config_.weight_decay) * params;
  if (config_.clip_norm > 0) {
    const float norm = grad.norm();
    if (norm > config_.clip_norm) grad *= static_cast<float>(config_.clip_norm) / norm;
  }
  ++t_;
  const float lr = static_cast<float>(config_.lr);
  if (config_.kind == "sgd") {
    m_ = static_cast<float>(config_.momentum) * m_ + grad;
    params -= lr * m_;
    return;
  }
  const float b1 = static_cast<float>(config_.beta1), b2 = static_cast<float>(config_.beta2);
  m_ = b1 * m_ + (1.0f - b1) * grad;
  v_ = b2 * v_ + (1.0f - b2) * grad.cwiseProduct(grad);
  const float c1 = 1.0f - std::pow(b1, static_cast<float>(t_)), c2 = 1.0f - std::pow(b2, static_cast<float>(t_));
  const float step = lr * std::sqrt(c2) / c1;
  params.array() -= step * m_.array() / (v_.array().sqrt() + static_cast<float>(config_.eps) * std::sqrt(c2));
}

}  // namespace ft
