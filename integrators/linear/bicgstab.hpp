#pragma once
// Preconditioned BiCGSTAB (van der Vorst, "Bi-CGSTAB: a fast and smoothly
// converging variant of Bi-CG for the solution of nonsymmetric linear
// systems", SIAM J. Sci. Stat. Comput. 13, 1992; right preconditioning as in
// Saad, "Iterative Methods for Sparse Linear Systems", 2nd ed., alg. 9.5
// with K ~ A):
//   r = b - A x,  r^ = r,  p = r
//   repeat:  y = K^-1 p,  v = A y,  alpha = (r^, r) / (r^, v),  s = r - alpha v
//            z = K^-1 s,  t = A z,  omega = (t, s) / (t, t)
//            x += alpha y + omega z,  r = s - omega t
//            beta = (r^, r_new) / (r^, r) * alpha / omega,  p = r + beta (p - omega v)
// until |r| <= tol |b|.  When (r^, r) nearly vanishes (a breakdown) it
// restarts from the current x with r^ = r.  Its work vectors are sized once.

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include "sparse_rows.hpp"

namespace stepwise {

// z ~ A^{-1} r: a fixed linear operator.
class Preconditioner {
 public:
  virtual ~Preconditioner() = default;
  virtual void apply(const Eigen::VectorXd& r, Eigen::VectorXd& z) const = 0;
};

// K = diag(A)
class JacobiPreconditioner final : public Preconditioner {
 public:
  // False if A has a zero or non-finite diagonal entry.
  bool setup(const Eigen::SparseMatrix<double>& A);
  void apply(const Eigen::VectorXd& r, Eigen::VectorXd& z) const override;

 private:
  Eigen::VectorXd inverse_diagonal_;
};

// What a Krylov solve ended with
struct KrylovOutcome {
  bool converged = false;
  int iterations = 0;
  double relative_residual = 0.0;  // |b - A x| / |b|

  // The start of a solve from x = 0: sets x = 0 and returns |b|, or 0 when
  // the solve is already over (b = 0: converged; b not finite: not)
  double start(const Eigen::VectorXd& b, Eigen::VectorXd& x);
  // The end: a recurrence's residual drifts from b - A x by round-off, so
  // judge by the true one (r: work space)
  void judge(const SparseRows& A, const Eigen::VectorXd& b, const Eigen::VectorXd& x, double b_norm,
             double tolerance, Eigen::VectorXd& r);
};

class Bicgstab {
 public:
  using Outcome = KrylovOutcome;

  // Solve A x = b from x = 0 to |b - A x| <= tolerance |b|, at most
  // max_iterations iterations; A's products run on its loop's threads.
  Outcome solve(const SparseRows& A, const Preconditioner& K, const Eigen::VectorXd& b,
                Eigen::VectorXd& x, double tolerance, int max_iterations);

 private:
  Eigen::VectorXd r_, r_hat_, p_, v_, s_, t_, y_, z_;
};

}  // namespace stepwise
