#pragma once
// What every method offers, ours and the reference libraries' alike: a
// description (MethodInfo) and one call that advances a state from t0 to
// t_end, reporting what it cost (SolveStatistics) and how it ended.

#include <algorithm>
#include <complex>
#include <cstdint>
#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "ode_system.hpp"
#include "usage_error.hpp"

namespace stepwise {

struct MethodFormula;  // tableau/formula_methods.hpp

// How a method is told its step: a fixed dt; tolerances rtol/atol for its
// own step-size control; or either of the two (GSL's steppers, ARKODE's
// tables with an embedded error estimate), chosen by what the request gives.
enum class StepControl { fixed, adaptive, either };
// "fixed", "adaptive", "fixed|adaptive"
const char* to_string(StepControl control);

struct MethodInfo {
  std::string name;         // the registry name: "rk4", "cvode:bdf", "gsl:rk8pd"
  std::string family;       // "Runge-Kutta", "symplectic", "BDF", ...
  std::string source;       // "stepwise", "SUNDIALS CVODE 6.4.1", "GSL 2.7"
  std::string description;  // one line
  int order = 0;            // classical order p; 0 when it varies (CVODE)
  bool implicit = false;
  StepControl step_control = StepControl::fixed;
  bool needs_jacobian = false;
  bool needs_second_order = false;  // y = [x; v] with x' = v
  int evaluations_per_step = 0;     // derivative evaluations of one fixed step; 0 if it varies
  std::string step_note;            // what one "step" means when it is not the obvious
  // R(z) of one step on y' = lambda y, z = lambda h, where it is known (empty otherwise).
  std::function<std::complex<double>(std::complex<double>)> stability_function;
  // For a method on y = [x; v] only (needs_second_order), which has no R(z):
  // the largest omega h at which it is stable on x'' = -omega^2 x, where known.
  double oscillator_limit = 0.0;
  // The names SolveOptions::settings may hold for it (on the command line: --setting NAME=VALUE);
  // check_request refuses any other.
  std::vector<std::string> settings;
  // Its coefficients, for a method given by a Butcher table or a multistep
  // formula (the theory of `stepwise describe`); empty otherwise.
  std::shared_ptr<const MethodFormula> formula;
  // Can a run continue an earlier one (SolveOptions::continues)?  The
  // one-step methods of the fixed-step driver can; check_request refuses it
  // for every other.
  bool resumable = false;

  bool takes_setting(const std::string& name) const {
    return std::find(settings.begin(), settings.end(), name) != settings.end();
  }
  bool takes_dt() const { return step_control != StepControl::adaptive; }
  bool takes_tolerances() const { return step_control != StepControl::fixed; }
};

// How a solve ends.  A diverged run is a result (the state blew up); a failed
// one is a solver error (CVODE flag, Newton failure) with its message.
enum class SolveStatus { ok, diverged, failed };
const char* to_string(SolveStatus status);

struct SolveOptions {
  std::optional<double> dt;    // a fixed step: the step size
  std::optional<double> rtol;  // step-size control: the tolerances (defaults
  std::optional<double> atol;  // 1e-6 and 1e-9 when neither is given)
  std::uint64_t max_steps = 100'000'000;
  // Observer calls: every output_every-th step (and always the first and last
  // state), or, if output_times is not empty, at exactly those times
  // (increasing, within [t0, t_end]; output_cursor.hpp).
  std::uint64_t output_every = 1;
  std::vector<double> output_times;
  // Divergence: a state entry that is not finite, or whose magnitude exceeds
  // min(divergence_factor * max(1, max_i |y0_i|), largest_magnitude), ends the
  // run as diverged.  largest_magnitude bounds what the system can evaluate
  // finitely (a particle system's energies: ParticleSystem::largest_finite_magnitude).
  double divergence_factor = 1e8;
  double largest_magnitude = std::numeric_limits<double>::infinity();
  // Method-specific settings by name ("linear_solver" = "klu", "max_order" = "3").
  std::map<std::string, std::string> settings;
  // A fixed-step run that continues an earlier one from where it stopped (the
  // lab's live runs take a few steps per animation frame): the earlier run's
  // start and initial state.  Its steps stay on that run's grid
  // t_k = t_start + k h (t0 must be a grid point), its divergence bound is
  // that run's, and its messages count steps from there, so a run taken in
  // pieces computes what one run does, bit for bit.  The same method
  // instance must have run the earlier pieces: what it carries from step to
  // step (Verlet's last acceleration) is kept, not prepared afresh, once
  // steps_before > 0 (and the Newton and linear-solver counts of its
  // statistics then add up over the pieces).  For the one-step methods of
  // the fixed-step driver (MethodInfo::resumable); check_request refuses it
  // for any other method and for an adaptive run.
  struct Continued {
    double t_start = 0.0;
    double y0_magnitude = 0.0;  // max_i |y0_i| of the earlier run's initial state
    std::uint64_t steps_before = 0;
  };
  std::optional<Continued> continues;
};

struct SolveStatistics {
  std::uint64_t steps = 0;           // accepted steps
  std::uint64_t rejected_steps = 0;  // error-test failures of adaptive methods
  std::uint64_t rhs_evals = 0;       // derivative evaluations, counted by the system
  std::uint64_t jacobian_evals = 0;  // Jacobian evaluations, counted by the system
  std::uint64_t linear_solver_setups = 0;
  std::uint64_t linear_solves = 0;
  std::uint64_t newton_iterations = 0;
  std::uint64_t newton_failures = 0;
  std::uint64_t error_test_failures = 0;
  // Fixed steps that failed (Newton) and were retried as two halves, each
  // half again if it failed (fixed_step_method.hpp); the grid is kept
  std::uint64_t split_steps = 0;
  int last_order = 0;
  double last_step = 0.0;
  double wall_seconds = 0.0;
  std::string jacobian_source =
      "none";  // "analytic dense", "analytic sparse", "difference quotients", "none"
};

struct SolveResult {
  SolveStatus status = SolveStatus::ok;
  double t_reached = 0.0;
  std::uint64_t step_reached = 0;
  std::string message;  // empty when ok
  SolveStatistics statistics;
};

// Called with each output state; the span is valid only during the call.
using Observer = std::function<void(double t, std::span<const double> y)>;

class Integrator {
 public:
  virtual ~Integrator() = default;
  virtual const MethodInfo& info() const = 0;

  // Advance y (dimension n, in place) from t0 to t_end.  Throws UsageError for
  // an impossible request; reports divergence and solver failure in the result.
  virtual SolveResult integrate(const OdeSystem& system, double t0, double t_end,
                                std::span<double> y, const SolveOptions& options,
                                const Observer& observe = {}) = 0;
};

// The one check of a request, which every method's integrate() makes before
// any step: the settings the method takes (else UnknownSetting), a finite
// interval, the step control (a fixed-step method needs dt and no
// tolerances, an adaptive one tolerances and no dt, one that takes either
// gets one of the two), values that are finite and > 0, a fixed-step run
// within max_steps, the Jacobian or the second-order form the method needs
// (else MissingCapability), and output times that increase within
// [t0, t_end].  Returns how this run steps: fixed or adaptive.  Throws
// UsageError naming the parameters in braces ({dt}, {rtol}, {atol}).
StepControl check_request(const MethodInfo& method, const OdeSystem& system, double t0,
                          double t_end, const SolveOptions& options);

// rtol/atol of an adaptive solve, with the defaults 1e-6 and 1e-9 filled in.
double relative_tolerance(const SolveOptions& options);
double absolute_tolerance(const SolveOptions& options);

}  // namespace stepwise
