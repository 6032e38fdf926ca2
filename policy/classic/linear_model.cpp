#include "policy/classic/linear_model.h"

#include <Eigen/Dense>

#include <cmath>
#include <stdexcept>

namespace ft {

Eigen::MatrixXd MatrixExp(const Eigen::MatrixXd& m) {
  const double norm = m.cwiseAbs().rowwise().sum().maxCoeff();
  int squarings = 0;
  if (norm > 0.5) squarings = static_cast<int>(std::ceil(std::log2(norm / 0.5)));
  const Eigen::MatrixXd a = m / std::pow(2.0, squarings);
  Eigen::MatrixXd term = Eigen::MatrixXd::Identity(m.rows(), m.cols());
  Eigen::MatrixXd sum = term;
  for (int k = 1; k <= 14; ++k) {
    term = term * a / k;
    sum += term;
  }
  for (int i = 0; i < squarings; ++i) sum = sum * sum;
  return sum;
}

void ZeroOrderHold(const Eigen::MatrixXd& Ac, const Eigen::MatrixXd& Bc, double dt, LateralModel* model) {
  const Eigen::Index n = Ac.rows();
  Eigen::MatrixXd aug = Eigen::MatrixXd::Zero(n + 1, n + 1);
  aug.topLeftCorner(n, n) = Ac * dt;
  aug.topRightCorner(n, 1) = Bc * dt;
  const Eigen::MatrixXd e = MatrixExp(aug);
  model->A = e.topLeftCorner(n, n);
  model->B = e.topRightCorner(n, 1);
}

LateralModel DiscreteLateralModel(double v, double wheelbase, double lag, double delta_ff, double dt) {
  const double gain = v / (wheelbase * std::cos(delta_ff) * std::cos(delta_ff));
  LateralModel model;
  model.has_steer_state = lag > 1e-6;
  const int n = model.has_steer_state ? 3 : 2;
  Eigen::MatrixXd Ac = Eigen::MatrixXd::Zero(n, n), Bc = Eigen::MatrixXd::Zero(n, 1);
  Ac(0, 1) = v;
  if (model.has_steer_state) {
    Ac(1, 2) = gain;
    Ac(2, 2) = -1.0 / lag;
    Bc(2, 0) = 1.0 / lag;
  } else {
    Bc(1, 0) = gain;
  }
  ZeroOrderHold(Ac, Bc, dt, &model);
  return model;
}

Eigen::MatrixXd SolveDare(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
                          const Eigen::MatrixXd& R, Eigen::MatrixXd* K) {
  Eigen::MatrixXd P = Q;
  for (int it = 0; it < 10000; ++it) {
    const Eigen::MatrixXd S = R + B.transpose() * P * B;
    const Eigen::MatrixXd gain = S.ldlt().solve(B.transpose() * P * A);
    const Eigen::MatrixXd next = Q + A.transpose() * P * (A - B * gain);
    const double change = (next - P).cwiseAbs().maxCoeff();
    P = 0.5 * (next + next.transpose());
    if (change <= 1e-10 * std::max(1.0, P.cwiseAbs().maxCoeff())) {
      if (K != nullptr) *K = (R + B.transpose() * P * B).ldlt().solve(B.transpose() * P * A);
      return P;
    }
  }
  throw std::runtime_error("SolveDare: Riccati iteration did not converge");
}

}  // namespace ft
