#pragma once
// A small dense QP solver for the MPC: minimise 1/2 z'Pz + q'z subject to lo <= Az <= hi, by the
// alternating direction method of multipliers (the OSQP iteration, without its scaling): one Cholesky
// factorisation of P + sigma I + rho A'A per solve, then cheap iterations; warm-started from the last answer.

#include <Eigen/Core>

namespace ft {

struct QpResult {
  Eigen::VectorXd z;
  int iterations = 0;
  bool converged = false;
};

struct QpSettings {
  double rho = 0.1, sigma = 1e-6, alpha = 1.6;
  double eps = 1e-6;  ///< absolute tolerance on primal and dual residuals
  int max_iterations = 4000;
};

/// `warm` (may be empty) is the starting z; its size must match P.
QpResult SolveQpAdmm(const Eigen::MatrixXd& P, const Eigen::VectorXd& q, const Eigen::MatrixXd& A,
                     const Eigen::VectorXd& lo, const Eigen::VectorXd& hi, const Eigen::VectorXd& warm,
                     const QpSettings& settings = QpSettings());

}  // namespace ft
