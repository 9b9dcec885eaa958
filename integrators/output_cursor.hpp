#pragma once
// When a run shows its state to the observer: one schedule that every method
// follows, ours and the libraries' alike.
//   Without output times: at t0, after every output_every-th step, and after
//     the step that reaches t_end.
//   With output times (increasing, within [t0, t_end]): at exactly those
//     times.  The methods step to them: a fixed-step or embedded-pair method
//     ends a step there, CVODE and ARKODE interpolate or stop there, GSL's
//     evolve stops there.
// A run that diverges or fails shows nothing after its last good state.

#include <cstdint>
#include <span>
#include <vector>

#include "integrator.hpp"

namespace stepwise {

class OutputCursor {
 public:
  OutputCursor(const SolveOptions& options, double t0, double t_end, const Observer& observe);

  // Shows y(t0), unless output times are given and start later.
  void start(std::span<const double> y0);
  // Where the next step must end at the latest: the next output time, else t_end.
  double target() const { return next_ != times_.end() ? *next_ : t_end_; }
  // After accepted step n, which reached t with state y (t is target()
  // exactly when the step landed there): shows y if it is due.
  void stepped(std::uint64_t n, double t, std::span<const double> y);

  bool observing() const { return static_cast<bool>(observe_); }
  bool has_output_times() const { return !times_.empty(); }

 private:
  const Observer& observe_;
  const std::vector<double>& times_;
  std::vector<double>::const_iterator next_;
  std::uint64_t every_;
  double t0_, t_end_;
};

// The grid of a fixed-step run: t_k = t0 + k h for k = 0..N, the last point
// t_end itself.  N = (t_end - t0)/h when that is whole up to rounding (1e-12
// relative, some 4500 ulps: T = 0.6 with h = 1e-5 gives 59999.99999999999, so
// 60000 steps, not a 60001st of 1e-13), else one more than its whole part,
// the last step then shorter.  Times are computed from k, never summed, so
// frames sit at exactly t0 + k h.  An output time between grid points ends a
// shorter step, and the grid goes on after it.  A grid may start before t0,
// at t_start (a continued run, SolveOptions::continues): t0 is then its
// point k = round((t0 - t_start)/h) and the steps go on from there.
class StepGrid {
 public:
  StepGrid(double t0, double t_end, double h) : StepGrid(t0, t_end, h, t0) {}
  StepGrid(double t0, double t_end, double h, double t_start);
  // Where the next step ends: the next grid point, or `target` if it comes
  // first; a target within 1e-9 h of a grid point is taken for that point.
  double next_end(double target);
  // The step to next_end() was taken.
  void passed() {
    if (on_grid_) ++k_;
  }
  std::uint64_t points() const { return N_; }

 private:
  double t0_, t_end_, h_;
  std::uint64_t N_, k_ = 0;
  bool on_grid_ = true;
};

// The step after an accepted one of size h_n, whose controller proposes h_new:
// a step that was shortened to land on a target (h_n < h_proposed, the size
// proposed before it) keeps that proposal, so output times cost at most one
// extra step each instead of restarting the step size from a sliver.
inline double step_after(double h_new, double h_n, double h_proposed, bool landed) {
  return landed && h_n < h_proposed && h_new < h_proposed ? h_proposed : h_new;
}

}  // namespace stepwise
