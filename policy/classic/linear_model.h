#pragma once
// Linear lateral error models for LQR and MPC, and their discrete-time tools.
//
// Kinematic bicycle about the reference with curvature feed-forward delta_ff = atan(L kappa), linearised at
// speed v and small heading error, in deviation variables (delta~ = delta - delta_ff, u~ = u - delta_ff):
//   l'       = v dtheta
//   dtheta'  = v / (L cos^2(delta_ff)) delta~
//   delta~'  = (u~ - delta~) / lag           (state dropped when lag = 0: then delta~ = u~)

#include <Eigen/Core>

namespace ft {

struct LateralModel {
  Eigen::MatrixXd A, B;  ///< discrete: x_{k+1} = A x_k + B u_k; x = [l, dtheta(, delta~)]
  bool has_steer_state = false;
};

/// The discrete model for step dt (s), exact zero-order hold (matrix exponential).
LateralModel DiscreteLateralModel(double v, double wheelbase, double lag, double delta_ff, double dt);

/// A and B of the continuous x' = Ac x + Bc u over step dt with the input held (exact, by MatrixExp).
void ZeroOrderHold(const Eigen::MatrixXd& Ac, const Eigen::MatrixXd& Bc, double dt, LateralModel* model);

/// exp(M) by scaling and squaring with a Taylor series (small dense matrices).
Eigen::MatrixXd MatrixExp(const Eigen::MatrixXd& m);

/// Stabilising solution P of the discrete algebraic Riccati equation and the gain K = (R + B'PB)^-1 B'PA.
/// @throws std::runtime_error when the iteration does not converge.
Eigen::MatrixXd SolveDare(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
                          const Eigen::MatrixXd& R, Eigen::MatrixXd* K);

}  // namespace ft
