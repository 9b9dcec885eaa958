// A linear multistep method from its formula (formula_methods.hpp).
#include <cmath>

#include "../fixed_step_method.hpp"
#include "../implicit_stage.hpp"
#include "../registry.hpp"
#include "runge_kutta_methods.hpp"

namespace stepwise::tableau {
namespace {

class MultistepMethod final : public FixedStepMethod {
 public:
  MultistepMethod(MethodInfo info, const MultistepFormula& formula, const std::string& start)
      : FixedStepMethod(std::move(info), /*resumable=*/false), k_(formula.steps()) {
    for (const Coefficient& a : formula.alpha) alpha_.push_back(a.value);
    for (const Coefficient& b : formula.beta) beta_.push_back(b.value);
    start_ = make_method(start);
  }

  void prepare(const OdeSystem& system, const SolveOptions& options) override {
    const std::size_t n = system.dimension();
    start_options_ = options;
    start_options_.output_times.clear();
    start_options_.output_every = 1;
    // Only the settings the start method takes
    std::erase_if(start_options_.settings, [&](const auto& setting) {
      return !start_->info().takes_setting(setting.first);
    });
    if (implicit()) stage_.prepare(system, options);
    y_.assign(k_, std::vector<double>(n, 0.0));
    f_.assign(k_, std::vector<double>(n, 0.0));
    a_.assign(n, 0.0);
    known_ = 0;
    h_ = 0.0;
    started_ = {};
  }

  void step(const OdeSystem& system, double t_n, double h, std::span<double> y) override {
    // History y_{n-k+1} .. y_n at slots (first_ + j) % k; a new step size starts over
    if (known_ == 0 || std::abs(h - h_) > 1e-12 * h_) {
      known_ = 0;
      h_ = h;
      push(system, t_n, y);
    }
    if (known_ < k_) {
      // The start method makes the first k - 1 steps, each one step of its own
      start_options_.dt = h;
      const SolveResult started = start_->integrate(system, t_n, t_n + h, y, start_options_);
      if (started.status != SolveStatus::ok)
        throw StepFailure("the start method " + start_->info().name + ": " + started.message);
      add(started.statistics);
      push(system, t_n + h, y);
      return;
    }
    // a = (h sum_{j<k} beta_j f_{n+j} - sum_{j<k} alpha_j y_{n+j}) / alpha_k
    std::fill(a_.begin(), a_.end(), 0.0);
    for (std::size_t j = 0; j < k_; ++j) {
      const std::vector<double>& yj = y_[slot(j)];
      const std::vector<double>& fj = f_[slot(j)];
      for (std::size_t m = 0; m < a_.size(); ++m) a_[m] += h * beta_[j] * fj[m] - alpha_[j] * yj[m];
    }
    for (double& x : a_) x /= alpha_[k_];
    const double tau = t_n + h;
    if (!implicit()) {
      std::copy(a_.begin(), a_.end(), y.begin());
      push(system, tau, y);
      return;
    }
    // y_{n+k} = a + g f(t_{n+k}, y_{n+k}), g = h beta_k / alpha_k, from the extrapolated guess
    const double g = h * beta_[k_] / alpha_[k_];
    const std::vector<double>& last = y_[slot(k_ - 1)];
    const std::vector<double>& before = y_[slot(k_ >= 2 ? k_ - 2 : k_ - 1)];
    for (std::size_t m = 0; m < y.size(); ++m) y[m] = 2.0 * last[m] - before[m];
    stage_.solve(system, tau, g, a_, y);
    // f(y_{n+k}) = (y_{n+k} - a) / g, without another evaluation
    first_ = (first_ + 1) % k_;
    std::vector<double>& newest_y = y_[slot(k_ - 1)];
    std::vector<double>& newest_f = f_[slot(k_ - 1)];
    for (std::size_t m = 0; m < y.size(); ++m) {
      newest_y[m] = y[m];
      newest_f[m] = (y[m] - a_[m]) / g;
    }
  }

  void add_statistics(SolveStatistics& statistics) const override {
    statistics.newton_iterations += started_.newton_iterations;
    statistics.linear_solver_setups += started_.linear_solver_setups;
    statistics.linear_solves += started_.linear_solves;
    if (implicit()) stage_.add_statistics(statistics);
  }

 private:
  bool implicit() const { return beta_[k_] != 0.0; }
  void add(const SolveStatistics& s) {
    started_.newton_iterations += s.newton_iterations;
    started_.linear_solver_setups += s.linear_solver_setups;
    started_.linear_solves += s.linear_solves;
  }
  std::size_t slot(std::size_t j) const { return (first_ + j) % k_; }
  // Append (y, f(t, y)) as the newest entry, dropping the oldest once k are known
  void push(const OdeSystem& system, double t, std::span<const double> y) {
    std::size_t at;
    if (known_ < k_) {
      first_ = 0;
      at = known_++;
    } else {
      first_ = (first_ + 1) % k_;
      at = slot(k_ - 1);
    }
    std::copy(y.begin(), y.end(), y_[at].begin());
    system.derivative(t, y, f_[at]);
  }

  std::size_t k_;
  std::vector<double> alpha_, beta_;
  std::unique_ptr<Integrator> start_;
  SolveOptions start_options_;
  SolveStatistics started_;
  ImplicitStage stage_;
  std::vector<std::vector<double>> y_, f_;
  std::vector<double> a_;
  std::size_t known_ = 0, first_ = 0;
  double h_ = 0.0;
};

}  // namespace

std::unique_ptr<Integrator> make_multistep_method(MethodInfo info, const MultistepFormula& formula,
                                                  const std::string& start) {
  return std::make_unique<MultistepMethod>(std::move(info), formula, start);
}

}  // namespace stepwise::tableau
