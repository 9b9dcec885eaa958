#pragma once
// The nonlinear equation of every one-stage implicit method here,
//   Y = a + g f(tau, Y),          g = gamma h,
// solved by Newton's method on F(Y) = Y - a - g f(tau, Y) with
// F'(Y) = I - g J:   (I - g J) dY = -F(Y),  Y += dY.
// J is evaluated and factored once per step at the starting guess (modified
// Newton) and refreshed at the current iterate when the matrix contracts
// slowly: an update more than 0.3 of the one before it with the same matrix.
// (The first update with a new matrix, compared with the last of the old
// one, is a ratio of two matrices' updates: it refreshes only if it grew.)
// With a fresh J a step that does not reduce the residual |F|_2 is halved
// (Armijo backtracking, at most 6 times), which keeps Newton on course
// through strongly nonlinear steps; where no damping helps (a kink: a contact
// switching on) the full step is taken with a fresh J at its end.  An older
// J's direction that raises the residual is dropped (unless within the
// tolerances), and J is refreshed at Y for the next: taken, it can carry the
// iterate far off (on the 32 x 32 cloth at k = 5e5, dt = 1e-2, 0.2 s: seven
// steps split in halves when it was taken, none since).  A dropped direction
// counts as an iteration and a solve.
//
// A Krylov solve (the iterative kind) stops at the relative residual 1e-3,
// or linear_rtol if set: an inexact Newton step (Dembo, Eisenstat & Steihaug,
// SIAM J. Numer. Anal. 19, 1982), whose error the next iteration corrects.
// The forcing bounds the residual, not the update's error, which can reach
// cond(I - g J) 1e-3: on systems that ill-conditioned theta measures the
// Krylov solves as much as Newton (a smaller linear_rtol, or the direct
// solver, then pays).
//
// The solve fails after 40 iterations, or on a non-finite residual with a
// fresh J.  Converged when the scaled update
// |dY| = max_i |dY_i| / (atol + rtol |Y_i|) is at most 1, or when the
// contraction rate theta = |dY_k| / |dY_k-1| < 1 of one matrix bounds the
// updates still to come, theta / (1 - theta) |dY_k| <= 1 (Hairer-Wanner
// IV.8), with rtol = 1e-10, atol = 1e-12 unless settings
// "newton_rtol"/"newton_atol" say.

#include <span>
#include <vector>

#include "integrator.hpp"
#include "linear/shifted_linear_solver.hpp"

namespace stepwise {

class ImplicitStage {
 public:
  // The buffers for this system, Newton's tolerances and the linear solver's settings.
  void prepare(const OdeSystem& system, const SolveOptions& options);

  // Solve for Y in place (Y holds the starting guess).  Throws StepFailure.
  void solve(const OdeSystem& system, double tau, double g, std::span<const double> a,
             std::span<double> Y);

  // Newton iterations, failures (refreshes that did not save the step),
  // factorizations and linear solves so far.
  void add_statistics(SolveStatistics& statistics) const;
  ShiftedLinearSolver& linear_solver() { return linear_; }

 private:
  double weighted_norm(std::span<const double> dY, std::span<const double> Y) const;

  ShiftedLinearSolver linear_;
  double rtol_ = 1e-10, atol_ = 1e-12;
  double forcing_ = 1e-3;  // the Krylov solves' relative residual
  int max_iterations_ = 40;
  std::vector<double> f_, residual_, residual_trial_, dY_, Y_trial_;
  std::uint64_t iterations_ = 0, failures_ = 0;
};

}  // namespace stepwise
