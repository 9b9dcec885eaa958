#include "conjugate_gradient.hpp"

#include <cmath>

namespace stepwise {

ConjugateGradient::Outcome ConjugateGradient::solve(const SparseRows& A, const Preconditioner& K,
                                                    const Eigen::VectorXd& b, Eigen::VectorXd& x,
                                                    double tolerance, int max_iterations) {
  const Eigen::Index n = b.size();
  for (Eigen::VectorXd* work : {&r_, &z_, &p_, &q_}) work->resize(n);
  Outcome outcome;
  const double b_norm = outcome.start(b, x);
  if (b_norm == 0.0) return outcome;
  const double limit = tolerance * b_norm;
  r_ = b;
  for (int start = 0; start < 3; ++start) {
    // (Re)start the recurrence from x with r = b - A x
    K.apply(r_, z_);
    p_ = z_;
    double rz = r_.dot(z_);
    bool definite = true;
    while (outcome.iterations < max_iterations) {
      ++outcome.iterations;
      A.multiply(p_, q_);
      const double curvature = p_.dot(q_);
      if (!(curvature > 0.0) || !(rz > 0.0)) {  // A or K is not definite (or NaN)
        definite = false;
        break;
      }
      const double alpha = rz / curvature;
      x += alpha * p_;
      r_ -= alpha * q_;
      if (r_.norm() <= limit) break;
      K.apply(r_, z_);
      const double rz_next = r_.dot(z_);
      p_ = z_ + (rz_next / rz) * p_;
      rz = rz_next;
    }
    // r_ becomes the true residual, the next start's
    outcome.judge(A, b, x, b_norm, tolerance, r_);
    if (outcome.converged || !definite || !std::isfinite(outcome.relative_residual) ||
        outcome.iterations >= max_iterations)
      break;
  }
  return outcome;
}

}  // namespace stepwise
