#include "embedded_pair_method.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "output_cursor.hpp"
#include "solve_support.hpp"
#include "vector_ops.hpp"

namespace stepwise {
namespace {

// sqrt(mean((e_i / sc_i)^2)) with sc_i = atol + rtol max(|a_i|, |b_i|)
double scaled_rms(std::span<const double> e, std::span<const double> a, std::span<const double> b,
                  double rtol, double atol) {
  double sum = 0.0;
  for (std::size_t i = 0; i < e.size(); ++i) {
    const double sc = atol + rtol * std::max(std::abs(a[i]), std::abs(b[i]));
    sum += (e[i] / sc) * (e[i] / sc);
  }
  return std::sqrt(sum / static_cast<double>(e.size()));
}

}  // namespace

// Starting step of Hairer, Norsett & Wanner (Solving ODEs I, sec. II.4).
double EmbeddedPairMethod::initial_step(const OdeSystem& system, double t0, double t_end,
                                        std::span<const double> y0, std::span<const double> f0,
                                        double rtol, double atol) {
  const std::vector<double> zero(y0.size(), 0.0);
  const double d0 = scaled_rms(y0, y0, zero, rtol, atol);
  const double d1 = scaled_rms(f0, y0, zero, rtol, atol);
  double h0 = (d0 < 1e-5 || d1 < 1e-5) ? 1e-6 : 0.01 * d0 / d1;
  h0 = std::min(h0, t_end - t0);
  // One explicit Euler step estimates the second derivative
  std::vector<double> y1(y0.size()), f1(y0.size()), df(y0.size());
  add_scaled(y0, h0, f0, y1);
  system.derivative(t0 + h0, y1, f1);
  for (std::size_t i = 0; i < df.size(); ++i) df[i] = f1[i] - f0[i];
  const double d2 = scaled_rms(df, y0, zero, rtol, atol) / h0;
  const double p = static_cast<double>(info_.order);
  const double h1 = std::max(d1, d2) <= 1e-15 ? std::max(1e-6, 1e-3 * h0)
                                               : std::pow(0.01 / std::max(d1, d2), 1.0 / (p + 1.0));
  return std::min({100.0 * h0, h1, t_end - t0});
}

// The fixed-step form: the pair's higher-order solution on the grid t0 + k h,
// every step accepted, the error estimate unused
void EmbeddedPairMethod::drive_fixed(const OdeSystem& system, double t0, double t_end, double h,
                                     std::span<double> y, const SolveOptions& options,
                                     OutputCursor& cursor, const DivergenceGuard& guard,
                                     SolveResult& result) {
  StepGrid grid(t0, t_end, h);
  double t = t0;
  std::uint64_t& n = result.statistics.steps;
  while (t < t_end) {
    if (n == options.max_steps) {
      result.status = SolveStatus::failed;
      result.message = "reached the maximum of " + std::to_string(options.max_steps) + " steps";
      break;
    }
    const double t_next = grid.next_end(cursor.target());
    attempt(system, t, t_next - t, y, f_n_, y_next_, f_next_, error_);
    std::copy(y_next_.begin(), y_next_.end(), y.begin());
    std::swap(f_n_, f_next_);
    ++n;
    grid.passed();
    t = t_next;
    if (guard.diverged(system, y)) {
      result.status = SolveStatus::diverged;
      result.message = divergence_message(t, n, guard.bound());
      break;
    }
    cursor.stepped(n, t, y);
  }
  result.t_reached = t;
  result.statistics.last_step = h;
}

SolveResult EmbeddedPairMethod::integrate(const OdeSystem& system, double t0, double t_end,
                                          std::span<double> y, const SolveOptions& options,
                                          const Observer& observe) {
  const bool fixed = check_request(info_, system, t0, t_end, options) == StepControl::fixed;
  prepare(system, options);
  const std::size_t n = system.dimension();
  f_n_.assign(n, 0.0);
  f_next_.assign(n, 0.0);
  y_next_.assign(n, 0.0);
  error_.assign(n, 0.0);
  const double rtol = relative_tolerance(options), atol = absolute_tolerance(options);
  const SolveMeter meter(system);
  const DivergenceGuard guard(y, options);
  OutputCursor cursor(options, t0, t_end, observe);

  SolveResult result;
  SolveStatistics& stats = result.statistics;
  double t = t0;
  cursor.start(y);
  system.derivative(t, y, f_n_);
  if (fixed) {
    drive_fixed(system, t0, t_end, *options.dt, y, options, cursor, guard, result);
    result.step_reached = stats.steps;
    stats.last_order = info_.order;
    meter.finish(stats);
    return result;
  }
  double h = initial_step(system, t0, t_end, y, f_n_, rtol, atol);
  const double exponent = 1.0 / (lower_order_ + 1.0);
  bool rejected_last = false;

  while (t < t_end) {
    if (stats.steps == options.max_steps) {
      result.status = SolveStatus::failed;
      result.message = "reached the maximum of " + std::to_string(options.max_steps) + " steps";
      break;
    }
    const double h_min = 16.0 * std::numeric_limits<double>::epsilon() * std::max(1.0, std::abs(t));
    if (h < h_min) {
      std::ostringstream out;
      out << "step size " << h << " fell below the round-off limit at t = " << t;
      result.status = SolveStatus::failed;
      result.message = out.str();
      break;
    }
    // Land exactly on the next output time or on t_end; a step within 1% of
    // it is stretched to land rather than leave a sliver (as Hairer's DOPRI5 does)
    const double target = cursor.target();
    const bool lands = t + 1.01 * h >= target;
    const double h_n = lands ? target - t : h;

    attempt(system, t, h_n, y, f_n_, y_next_, f_next_, error_);
    const double err = scaled_rms(error_, y, y_next_, rtol, atol);
    const bool finite = std::isfinite(err);
    if (finite && err <= 1.0) {
      // Accept
      t = lands ? target : t + h_n;
      std::copy(y_next_.begin(), y_next_.end(), y.begin());
      std::swap(f_n_, f_next_);
      ++stats.steps;
      stats.last_step = h_n;
      if (guard.diverged(system, y)) {
        result.status = SolveStatus::diverged;
        result.message = divergence_message(t, stats.steps, guard.bound());
        break;
      }
      cursor.stepped(stats.steps, t, y);
      const double growth =
          err == 0.0 ? 5.0 : std::min(5.0, std::max(0.2, 0.9 * std::pow(err, -exponent)));
      h = step_after(h_n * (rejected_last ? std::min(1.0, growth) : growth), h_n, h, lands);
      rejected_last = false;
    } else {
      // Reject and retry with a smaller step
      ++stats.rejected_steps;
      ++stats.error_test_failures;
      h = h_n * (finite ? std::max(0.2, 0.9 * std::pow(err, -exponent)) : 0.25);
      rejected_last = true;
    }
  }

  result.t_reached = t;
  result.step_reached = stats.steps;
  stats.last_order = info_.order;
  meter.finish(stats);
  return result;
}

}  // namespace stepwise
