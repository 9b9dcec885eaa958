#pragma once
// Preconditioned conjugate gradients (Hestenes & Stiefel 1952; Saad,
// "Iterative Methods for Sparse Linear Systems", 2nd ed., alg. 9.1), for A
// and K symmetric positive definite:
//   r = b,  z = K^-1 r,  p = z
//   repeat:  q = A p,  alpha = (r, z) / (p, q),  x += alpha p,  r -= alpha q
//            z = K^-1 r,  beta = (r_new, z_new) / (r, z),  p = z + beta p
// until |r| <= tol |b|.  One product with A and one with K^-1 an iteration,
// half of BiCGSTAB's.  Where the recurrence's r has drifted from the true
// b - A x by round-off, it restarts from the true one (at most twice).  A
// curvature (p, q) <= 0 or a non-finite one says that A or K is not
// definite: the solve stops there, not converged.  Its work vectors are
// sized once.

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include "bicgstab.hpp"

namespace stepwise {

class ConjugateGradient {
 public:
  using Outcome = KrylovOutcome;

  // Solve A x = b from x = 0 to |b - A x| <= tolerance |b|, at most
  // max_iterations iterations; A's products run on its loop's threads.
  Outcome solve(const SparseRows& A, const Preconditioner& K, const Eigen::VectorXd& b,
                Eigen::VectorXd& x, double tolerance, int max_iterations);

 private:
  Eigen::VectorXd r_, z_, p_, q_;
};

}  // namespace stepwise
