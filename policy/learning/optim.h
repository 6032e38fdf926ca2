#pragma once
// Optimisers over flat parameter vectors: SGD with momentum (the paper's choice) and Adam, with optional
// gradient-norm clipping. Their state is part of a checkpoint.

#include <Eigen/Core>

#include <string>

namespace ft {

struct OptimizerConfig {
  std::string kind = "adam";  ///< "adam" or "sgd"
  double lr = 1e-3;
  double momentum = 0.9;      ///< sgd
  double beta1 = 0.9, beta2 = 0.999, eps = 1e-8;  ///< adam
  double clip_norm = 0.0;     ///< 0 = no clipping; else the gradient is scaled to at most this L2 norm
  double weight_decay = 0.0;  ///< L2 coefficient added to the gradient
};

class Optimizer {
 public:
  Optimizer() = default;
  Optimizer(const OptimizerConfig& config, Eigen::Index size);
  /// params -= step(grad). `grad` may be modified (clipping, decay).
  void Step(Eigen::VectorXf& params, Eigen::VectorXf& grad);
  const OptimizerConfig& config() const { return config_; }
  Eigen::VectorXf& m() { return m_; }
  Eigen::VectorXf& v() { return v_; }
  long long& t() { return t_; }
  const Eigen::VectorXf& m() const { return m_; }
  const Eigen::VectorXf& v() const { return v_; }
  long long t() const { return t_; }

 private:
  OptimizerConfig config_;
  Eigen::VectorXf m_, v_;
  long long t_ = 0;
};

}  // namespace ft
