#pragma once
// What the implicit one-step methods share: the Newton stage solver, its
// settings, its statistics, and Newton's starting guess.  The guess
// extrapolates the last step's change, y_{n+1} ~ y_n + (h / h_prev)(y_n - y_{n-1}),
// which is close on a smooth solution (a stiff mode that the method damps
// contributes little to it), where y_n alone would leave Newton far off on
// large steps of strongly nonlinear systems.

#include "fixed_step_method.hpp"
#include "implicit_stage.hpp"

namespace stepwise {

// The settings an ImplicitStage takes (its linear solver, preconditioner,
// Jacobian form and memory), and Newton's tolerances where it iterates.
inline std::vector<std::string> implicit_stage_settings(bool newton) {
  std::vector<std::string> settings{"linear_solver", "preconditioner", "linear_rtol",
                                    "jacobian", "memory_limit"};
  if (newton) settings.insert(settings.end(), {"newton_rtol", "newton_atol"});
  return settings;
}

class ImplicitMethod : public FixedStepMethod {
 public:
  void add_statistics(SolveStatistics& statistics) const override {
    stage_.add_statistics(statistics);
  }

 protected:
  // Every implicit method takes the linear solver's settings; Newton's
  // tolerances too when it iterates (not the linearized method)
  explicit ImplicitMethod(MethodInfo info, bool newton = true)
      : FixedStepMethod(with_settings(std::move(info), newton)) {}
  void prepare_stage(const OdeSystem& system, const SolveOptions& options) {
    stage_.prepare(system, options);
    last_change_.assign(system.dimension(), 0.0);
    last_h_ = 0.0;
  }

  // Y = y_n + fraction (h / h_prev) (y_n - y_{n-1}): the guess for a stage
  // value at t_n + fraction h (y_n alone on the first step).
  void predict(std::span<const double> y_n, double h, double fraction, std::span<double> Y) const {
    const double scale = last_h_ > 0.0 ? fraction * h / last_h_ : 0.0;
    for (std::size_t i = 0; i < Y.size(); ++i) Y[i] = y_n[i] + scale * last_change_[i];
  }
  // Keep y_{n+1} - y_n for the next guess.
  void remember(std::span<const double> y_n, std::span<const double> y_next, double h) {
    for (std::size_t i = 0; i < y_n.size(); ++i) last_change_[i] = y_next[i] - y_n[i];
    last_h_ = h;
  }

  ImplicitStage stage_;

 private:
  static MethodInfo with_settings(MethodInfo info, bool newton) {
    info.settings = implicit_stage_settings(newton);
    return info;
  }

  std::vector<double> last_change_;
  double last_h_ = 0.0;
};

}  // namespace stepwise
