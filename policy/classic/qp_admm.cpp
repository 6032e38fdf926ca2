#include "policy/classic/qp_admm.h"

#include <Eigen/Cholesky>

namespace ft {

QpResult SolveQpAdmm(const Eigen::MatrixXd& P, const Eigen::VectorXd& q, const Eigen::MatrixXd& A,
                     const Eigen::VectorXd& lo, const Eigen::VectorXd& hi, const Eigen::VectorXd& warm,
                     const QpSettings& st) {
  const Eigen::Index n = P.rows();
  // rho relative to the cost's scale keeps the iteration count flat over weight choices.
  const double rho = st.rho * std::max(1e-9, P.diagonal().mean());
  const Eigen::LLT<Eigen::MatrixXd> llt(P + st.sigma * Eigen::MatrixXd::Identity(n, n) + rho * A.transpose() * A);
  QpResult r;
  Eigen::VectorXd x = warm.size() == n ? warm : Eigen::VectorXd::Zero(n);
  Eigen::VectorXd z = (A * x).cwiseMax(lo).cwiseMin(hi);
  Eigen::VectorXd y = Eigen::VectorXd::Zero(A.rows());
  for (int it = 1; it <= st.max_iterations; ++it) {
    const Eigen::VectorXd xt = llt.solve(st.sigma * x - q + A.transpose() * (rho * z - y));
    const Eigen::VectorXd zt = A * xt;
    x = st.alpha * xt + (1.0 - st.alpha) * x;
    const Eigen::VectorXd zr = st.alpha * zt + (1.0 - st.alpha) * z;
    const Eigen::VectorXd z_next = (zr + y / rho).cwiseMax(lo).cwiseMin(hi);
    y += rho * (zr - z_next);
    z = z_next;
    r.iterations = it;
    if (it % 10 == 0) {
      const double primal = (A * x - z).cwiseAbs().maxCoeff();
      const double dual = (P * x + q + A.transpose() * y).cwiseAbs().maxCoeff();
      if (primal < st.eps && dual < st.eps * std::max(1.0, q.cwiseAbs().maxCoeff())) {
        r.converged = true;
        break;
      }
    }
  }
  r.z = x;
  return r;
}

}  // namespace ft
