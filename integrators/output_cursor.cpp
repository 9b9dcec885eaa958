#include "output_cursor.hpp"

#include <algorithm>
#include <cmath>

namespace stepwise {

OutputCursor::OutputCursor(const SolveOptions& options, double t0, double t_end,
                           const Observer& observe)
    : observe_(observe),
      times_(options.output_times),
      next_(std::lower_bound(options.output_times.begin(), options.output_times.end(), t0)),
      every_(options.output_every == 0 ? 1 : options.output_every),
      t0_(t0),
      t_end_(t_end) {}

void OutputCursor::start(std::span<const double> y0) {
  if (times_.empty()) {
    if (observe_) observe_(t0_, y0);
  } else if (next_ != times_.end() && *next_ == t0_) {
    if (observe_) observe_(t0_, y0);
    ++next_;
  }
}

void OutputCursor::stepped(std::uint64_t n, double t, std::span<const double> y) {
  if (times_.empty()) {
    if (observe_ && (n % every_ == 0 || t >= t_end_)) observe_(t, y);
  } else if (next_ != times_.end() && t == *next_) {
    if (observe_) observe_(t, y);
    ++next_;
  }
}

StepGrid::StepGrid(double t0, double t_end, double h, double t_start)
    : t0_(t_start), t_end_(t_end), h_(h) {
  const double r = (t_end - t_start) / h;
  const double nearest = std::round(r);
  N_ = nearest >= 1.0 && std::abs(r - nearest) <= 1e-12 * nearest
           ? static_cast<std::uint64_t>(nearest)
           : static_cast<std::uint64_t>(std::ceil(r));
  k_ = static_cast<std::uint64_t>(std::round((t0 - t_start) / h));
}

double StepGrid::next_end(double target) {
  const double point = k_ + 1 >= N_ ? t_end_ : t0_ + static_cast<double>(k_ + 1) * h_;
  on_grid_ = !(target < point) || std::abs(target - point) <= 1e-9 * h_;
  return target < point || std::abs(target - point) <= 1e-9 * h_ ? target : point;
}

}  // namespace stepwise
