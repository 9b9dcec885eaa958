// Classic Runge-Kutta:
//   k1 = f(t_n, y_n),              k2 = f(t_n + h/2, y_n + h/2 k1),
//   k3 = f(t_n + h/2, y_n + h/2 k2), k4 = f(t_n + h, y_n + h k3),
//   y_{n+1} = y_n + h/6 (k1 + 2 k2 + 2 k3 + k4).
// Order 4.  R(z) = 1 + z + z^2/2 + z^3/6 + z^4/24: on the real axis stable for
// -2.785 <= z <= 0.

#include "own_methods.hpp"
#include "vector_ops.hpp"

namespace stepwise {
namespace {

class Rk4 final : public FixedStepMethod {
 public:
  Rk4()
      : FixedStepMethod({.name = "rk4",
                         .family = "Runge-Kutta (explicit)",
                         .source = "stepwise",
                         .description = "classic fourth-order Runge-Kutta",
                         .order = 4,
                         .evaluations_per_step = 4,
                         .stability_function = [](std::complex<double> z) { return 1.0 + z * (1.0 + z / 2.0 * (1.0 + z / 3.0 * (1.0 + z / 4.0))); }}) {}

  void prepare(const OdeSystem& system, const SolveOptions&) override {
    const std::size_t n = system.dimension();
    for (auto* k : {&k1_, &k2_, &k3_, &k4_, &y_stage_}) k->assign(n, 0.0);
  }

  void step(const OdeSystem& system, double t_n, double h, std::span<double> y) override {
    // The stage sums run where the system evaluates (for_each_part)
    system.derivative(t_n, y, k1_);
    add_scaled(system, y, 0.5 * h, k1_, y_stage_);
    system.derivative(t_n + 0.5 * h, y_stage_, k2_);
    add_scaled(system, y, 0.5 * h, k2_, y_stage_);
    system.derivative(t_n + 0.5 * h, y_stage_, k3_);
    add_scaled(system, y, h, k3_, y_stage_);
    system.derivative(t_n + h, y_stage_, k4_);
    // Combine the four slopes with Simpson's weights
    system.for_each_part([&](std::size_t begin, std::size_t end) {
      for (std::size_t i = begin; i < end; ++i)
        y[i] += h / 6.0 * (k1_[i] + 2.0 * k2_[i] + 2.0 * k3_[i] + k4_[i]);
    });
  }

 private:
  std::vector<double> k1_, k2_, k3_, k4_, y_stage_;
};

}  // namespace

std::unique_ptr<FixedStepMethod> make_rk4() { return std::make_unique<Rk4>(); }

}  // namespace stepwise
