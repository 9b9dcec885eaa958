#pragma once
// The nonlinear equation of every one-stage implicit method here,
//   Y = a + g f(tau, Y),          g = gamma h,
// solved by Newton's method on F(Y) = Y - a - g f(tau, Y) with
// F'(Y) = I - g J:   (I - g J) dY = -F(Y),  Y += dY.
// J is evaluated and factored once per step at the starting guess (modified
// Newton) and refreshed at the current iterate whenever an iteration shrinks
// the update by less than a factor 0.3.  With a fresh J a step that does not
// reduce the residual |F|_2 is halved (Armijo backtracking, at most 6
// times), which keeps Newton on course through strongly nonlinear steps;
// where no damping helps (a kink: a contact switching on) the full step is
// taken with a fresh J at its end.  The solve fails after 40 iterations or
// on a non-finite residual.  Converged when the scaled update
// |dY| = max_i |dY_i| / (atol + rtol |Y_i|) is at most 1, or when the
// contraction rate theta = |dY_k| / |dY_k-1| < 1 bounds the updates still to
// come, theta / (1 - theta) |dY_k| <= 1 (Hairer-Wanner IV.8), with
// rtol = 1e-10, atol = 1e-12 unless settings "newton_rtol"/"newton_atol" say.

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
  int max_iterations_ = 40;
  std::vector<double> f_, residual_, residual_trial_, dY_, Y_trial_;
  std::uint64_t iterations_ = 0, failures_ = 0;
};

}  // namespace stepwise
