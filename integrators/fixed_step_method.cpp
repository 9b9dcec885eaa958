#include "fixed_step_method.hpp"

#include <algorithm>
#include <cmath>

#include "output_cursor.hpp"
#include "solve_support.hpp"

namespace stepwise {

SolveResult FixedStepMethod::integrate(const OdeSystem& system, double t0, double t_end,
                                       std::span<double> y, const SolveOptions& options,
                                       const Observer& observe) {
  check_request(info_, system, t0, t_end, options);
  // A continued run keeps what this instance carried from its earlier pieces
  // (Verlet's last acceleration, counts of its statistics): the same instance ran them
  if (!options.continues || options.continues->steps_before == 0) prepare(system, options);
  // Only implicit methods fail a step (Newton); they keep the state to retry from
  saved_.assign(info_.implicit ? max_split_depth + 1 : 0, std::vector<double>(y.size()));
  const SolveMeter meter(system);
  const DivergenceGuard guard(y, options);
  OutputCursor cursor(options, t0, t_end, observe);
  const double h = *options.dt;
  StepGrid grid(t0, t_end, h, options.continues ? options.continues->t_start : t0);
  // Steps are numbered in messages from the start of the run this one continues
  const std::uint64_t before = options.continues ? options.continues->steps_before : 0;

  SolveResult result;
  double t = t0;
  std::uint64_t n = 0;
  cursor.start(y);
  while (t < t_end) {
    if (n == options.max_steps) {
      result.status = SolveStatus::failed;
      result.message = "reached the maximum of " + std::to_string(options.max_steps) + " steps";
      break;
    }
    // Step to the next grid point, or to an output time before it
    const double t_next = grid.next_end(cursor.target());
    try {
      advance(system, t, t_next - t, y, 0, result.statistics.split_steps);
    } catch (const StepFailure& failure) {
      // The run ends at the failed step's start, in that state
      if (!saved_.empty()) std::copy(saved_[0].begin(), saved_[0].end(), y.begin());
      result.status = SolveStatus::failed;
      result.message =
          "step " + std::to_string(before + n + 1) + " from t = " + std::to_string(t) + " failed" +
          (saved_.empty() ? std::string()
                          : " even in " + std::to_string(1 << max_split_depth) + " sub-steps") +
          ": " + failure.what();
      break;
    }
    ++n;
    grid.passed();
    t = t_next;

    if (guard.diverged(system, y)) {
      result.status = SolveStatus::diverged;
      result.message = divergence_message(t, before + n, guard.bound());
      break;  // the observer has seen every finite state; this one is not shown
    }
    cursor.stepped(n, t, y);
  }

  result.t_reached = t;
  result.step_reached = n;
  result.statistics.steps = n;
  result.statistics.last_step = h;
  result.statistics.last_order = info_.order;
  add_statistics(result.statistics);
  meter.finish(result.statistics);
  return result;
}

void FixedStepMethod::advance(const OdeSystem& system, double t, double h, std::span<double> y,
                              int depth, std::uint64_t& splits) {
  if (saved_.empty()) return step(system, t, h, y);
  std::vector<double>& start = saved_[std::size_t(depth)];
  std::copy(y.begin(), y.end(), start.begin());
  try {
    step(system, t, h, y);
  } catch (const StepFailure&) {
    if (depth == max_split_depth) throw;
    std::copy(start.begin(), start.end(), y.begin());
    ++splits;
    const double t_half = t + 0.5 * h;
    advance(system, t, t_half - t, y, depth + 1, splits);
    advance(system, t_half, (t + h) - t_half, y, depth + 1, splits);
  }
}

}  // namespace stepwise
