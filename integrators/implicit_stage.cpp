#include "implicit_stage.hpp"

#include <cmath>
#include <sstream>

#include "fixed_step_method.hpp"
#include "solve_support.hpp"

namespace stepwise {

void ImplicitStage::prepare(const OdeSystem& system, const SolveOptions& options) {
  rtol_ = positive_setting(options, "newton_rtol", 1e-10);
  atol_ = positive_setting(options, "newton_atol", 1e-12);
  // Newton's Krylov solves stop at a relative residual of 1e-3 unless the
  // user asked for linear_rtol
  forcing_ = positive_setting(options, "linear_rtol", 1e-3, 1.0);
  const std::size_t n = system.dimension();
  linear_.prepare(system, options);
  f_.assign(n, 0.0);
  residual_.assign(n, 0.0);
  residual_trial_.assign(n, 0.0);
  dY_.assign(n, 0.0);
  Y_trial_.assign(n, 0.0);
  iterations_ = failures_ = 0;
}

double ImplicitStage::weighted_norm(std::span<const double> dY, std::span<const double> Y) const {
  double norm = 0.0;
  for (std::size_t i = 0; i < dY.size(); ++i)
    norm = std::max(norm, std::abs(dY[i]) / (atol_ + rtol_ * std::abs(Y[i])));
  return std::isnan(norm) ? INFINITY : norm;
}

void ImplicitStage::solve(const OdeSystem& system, double tau, double g, std::span<const double> a,
                          std::span<double> Y) {
  const std::size_t n = Y.size();
  // F(Y) = Y - a - g f(tau, Y) into `out`; returns |F|_2 (the line search's
  // merit: a Newton direction with the exact J descends on it)
  const auto residual = [&](std::span<const double> at, std::span<double> out) {
    double sum = 0.0;
    system.derivative(tau, at, f_);
    for (std::size_t i = 0; i < n; ++i) {
      out[i] = at[i] - a[i] - g * f_[i];
      sum += out[i] * out[i];
    }
    return std::isfinite(sum) ? std::sqrt(sum) : INFINITY;
  };
  double F_size = residual(Y, residual_);
  linear_.factor(system, tau, Y, g);
  bool fresh = true;  // J was evaluated at the current iterate
  double previous_step = INFINITY;
  for (int k = 0; k < max_iterations_; ++k) {
    // Newton direction: (I - g J) dY = -F(Y)
    for (std::size_t i = 0; i < n; ++i) residual_[i] = -residual_[i];
    linear_.solve(residual_, dY_, forcing_);
    ++iterations_;
    // Damp the step until the residual shrinks (at most 6 halvings); if no
    // damping helps (a kink, such as a contact switching on), take the full
    // step: the Jacobian at the new iterate knows the new regime
    double alpha = 1.0, trial_size = INFINITY;
    bool descended = false;
    for (int halving = 0; halving <= 6; ++halving) {
      for (std::size_t i = 0; i < n; ++i) Y_trial_[i] = Y[i] + alpha * dY_[i];
      trial_size = residual(Y_trial_, residual_trial_);
      descended = trial_size <= (1.0 - 1e-4 * alpha) * F_size;
      if (descended || !fresh) break;
      alpha *= 0.5;
    }
    if (!descended && !fresh && weighted_norm(dY_, Y_trial_) > 1.0) {
      // The old matrix's direction raised the residual (and is not within the
      // tolerances): drop it, and take the next direction from J at Y itself
      // (residual_ holds -F(Y))
      for (std::size_t i = 0; i < n; ++i) residual_[i] = -residual_[i];
      linear_.factor(system, tau, Y, g);
      fresh = true;
      continue;
    }
    if (!descended && alpha < 1.0) {
      alpha = 1.0;
      for (std::size_t i = 0; i < n; ++i) Y_trial_[i] = Y[i] + dY_[i];
      trial_size = residual(Y_trial_, residual_trial_);
    }
    if (!std::isfinite(trial_size)) break;
    const double step = alpha * weighted_norm(dY_, Y_trial_);
    std::copy(Y_trial_.begin(), Y_trial_.end(), Y.begin());
    std::swap(residual_, residual_trial_);
    F_size = trial_size;
    // Converged: this update is within the tolerances, or, contracting at the
    // rate theta = |dY_k| / |dY_k-1| < 1, the updates still to come add up to
    // at most theta / (1 - theta) |dY_k| <= 1 (Hairer & Wanner, Solving ODEs
    // II, section IV.8, eq. 8.10); theta only between two updates of one
    // matrix (a ratio across a refresh is not a contraction rate)
    const double theta = k > 0 && !fresh ? step / previous_step : INFINITY;
    if (alpha == 1.0 && (step <= 1.0 || (theta < 1.0 && theta / (1.0 - theta) * step <= 1.0)))
      return;
    // Refresh J at the current iterate when the step had to be damped or did
    // not descend, or when the matrix contracts slowly: rate above 0.3
    // between two of its own updates; the first update of a new matrix,
    // measured against the old one's, only if it grew
    const bool slow = fresh ? step > previous_step : theta > 0.3;
    if (alpha < 1.0 || !descended || slow) {
      linear_.factor(system, tau, Y, g);
      fresh = true;
    } else {
      fresh = false;
    }
    previous_step = step;
  }
  ++failures_;
  std::ostringstream out;
  out << "Newton's method did not converge for Y = a + g f(t, Y) at t = " << tau << " (g = " << g
      << ")";
  throw StepFailure(out.str());
}

void ImplicitStage::add_statistics(SolveStatistics& statistics) const {
  statistics.newton_iterations += iterations_;
  statistics.newton_failures += failures_;
  statistics.linear_solver_setups += linear_.factorizations();
  statistics.linear_solves += linear_.solves();
  statistics.jacobian_source = linear_.description();
}

}  // namespace stepwise
