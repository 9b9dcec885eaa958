#pragma once
// A one-step method with a fixed step h: the stepper advances y_n to y_{n+1};
// the driver (integrate) owns the loop, the divergence test and the observer.

#include <stdexcept>
#include <vector>

#include "integrator.hpp"

namespace stepwise {

// A step that cannot be completed (Newton did not converge, a singular
// matrix); the driver ends the run as failed with the time and step.
class StepFailure : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class FixedStepMethod : public Integrator {
 public:
  const MethodInfo& info() const final { return info_; }

  // Steps on the grid t_k = t0 + k h (h = dt), N = (t_end - t0)/h of them when
  // that is whole up to rounding, else the last one shortened to land on
  // t_end; an output time between grid points is landed on by a shorter
  // step, and the grid goes on after it (output_cursor.hpp).  A step that
  // fails (StepFailure: Newton did not converge) is retried from its start
  // as two steps of half the size, each split again if it fails, down to
  // h / 2^max_split_depth, so the run still lands on the user's grid; the
  // splits are counted (SolveStatistics::split_steps).
  static constexpr int max_split_depth = 10;
  SolveResult integrate(const OdeSystem& system, double t0, double t_end, std::span<double> y,
                        const SolveOptions& options, const Observer& observe = {}) final;

  // One step y_n -> y_{n+1} of size h from t_n, in place.  prepare() first.
  virtual void step(const OdeSystem& system, double t_n, double h, std::span<double> y) = 0;
  // Before a run: size the work buffers for this system, read the method's
  // settings from the options (check_request has refused unknown ones), and
  // forget any state carried from an earlier run.
  virtual void prepare(const OdeSystem& system, const SolveOptions& options) = 0;
  // Add what the method counted itself (Newton iterations, linear solves).
  virtual void add_statistics(SolveStatistics& /*statistics*/) const {}

 protected:
  // resumable: a run can continue an earlier one (SolveOptions::continues);
  // a multistep formula, whose start-up run and history do not, says false
  explicit FixedStepMethod(MethodInfo info, bool resumable = true) : info_(std::move(info)) {
    info_.resumable = resumable;
  }

 private:
  // One step of size h from t, split in halves where it fails
  void advance(const OdeSystem& system, double t, double h, std::span<double> y, int depth,
               std::uint64_t& splits);

  MethodInfo info_;
  std::vector<std::vector<double>> saved_;  // y at the start of each level of splitting
};

}  // namespace stepwise
