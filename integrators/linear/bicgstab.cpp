#include "bicgstab.hpp"

#include <cmath>
#include <limits>

namespace stepwise {

bool JacobiPreconditioner::setup(const Eigen::SparseMatrix<double>& A) {
  inverse_diagonal_ = A.diagonal();
  if (!(inverse_diagonal_.array().abs() > 0.0).all() || !inverse_diagonal_.allFinite())
    return false;
  inverse_diagonal_ = inverse_diagonal_.cwiseInverse();
  return true;
}

void JacobiPreconditioner::apply(const Eigen::VectorXd& r, Eigen::VectorXd& z) const {
  z = inverse_diagonal_.cwiseProduct(r);
}

double KrylovOutcome::start(const Eigen::VectorXd& b, Eigen::VectorXd& x) {
  x.setZero(b.size());
  const double b_norm = b.norm();
  if (b_norm == 0.0) converged = true;
  return std::isfinite(b_norm) ? b_norm : 0.0;
}

void KrylovOutcome::judge(const SparseRows& A, const Eigen::VectorXd& b, const Eigen::VectorXd& x,
                          double b_norm, double tolerance, Eigen::VectorXd& r) {
  A.residual(b, x, r);
  relative_residual = r.norm() / b_norm;
  converged = relative_residual <= tolerance;
}

Bicgstab::Outcome Bicgstab::solve(const SparseRows& A, const Preconditioner& K,
                                  const Eigen::VectorXd& b, Eigen::VectorXd& x, double tolerance,
                                  int max_iterations) {
  const Eigen::Index n = b.size();
  for (Eigen::VectorXd* work : {&r_, &r_hat_, &p_, &v_, &s_, &t_, &y_, &z_}) work->resize(n);
  Outcome outcome;
  const double b_norm = outcome.start(b, x);
  if (b_norm == 0.0) return outcome;
  const double limit = tolerance * b_norm;
  constexpr double breakdown =
      std::numeric_limits<double>::epsilon() * std::numeric_limits<double>::epsilon();
  r_ = b;
  for (int start = 0; start < 3; ++start) {
    // (Re)start the recurrence from x with r = b - A x, r^ = r
    r_hat_ = r_;
    p_ = r_;
    double rho = r_hat_.squaredNorm(), r_hat_norm2 = rho;
    while (outcome.iterations < max_iterations) {
      ++outcome.iterations;
      K.apply(p_, y_);
      A.multiply(y_, v_);
      const double alpha = rho / r_hat_.dot(v_);
      s_ = r_ - alpha * v_;
      if (s_.norm() <= limit) {
        x += alpha * y_;
        break;
      }
      K.apply(s_, z_);
      A.multiply(z_, t_);
      const double t_norm2 = t_.squaredNorm();
      const double omega = t_norm2 > 0.0 ? t_.dot(s_) / t_norm2 : 0.0;
      x += alpha * y_ + omega * z_;
      r_ = s_ - omega * t_;
      const double r_norm = r_.norm();
      if (!std::isfinite(r_norm) || r_norm <= limit || omega == 0.0) break;
      const double rho_next = r_hat_.dot(r_);
      if (std::abs(rho_next) < breakdown * r_hat_norm2) {
        // r has become orthogonal to r^: restart the recurrence from here
        r_hat_ = r_;
        p_ = r_;
        rho = r_hat_norm2 = r_.squaredNorm();
        continue;
      }
      const double beta = (rho_next / rho) * (alpha / omega);
      rho = rho_next;
      p_ = r_ + beta * (p_ - omega * v_);
    }
    outcome.judge(A, b, x, b_norm, tolerance, r_);
    if (outcome.converged || !std::isfinite(outcome.relative_residual) ||
        outcome.iterations >= max_iterations)
      break;
  }
  return outcome;
}

}  // namespace stepwise
