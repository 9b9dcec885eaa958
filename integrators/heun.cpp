// Heun (explicit trapezoidal): predict with forward Euler, correct with the
// trapezoidal rule:
//   k1 = f(t_n, y_n),  k2 = f(t_n + h, y_n + h k1),  y_{n+1} = y_n + h/2 (k1 + k2).
// Order 2.  R(z) = 1 + z + z^2/2: on the real axis stable for -2 <= z <= 0.

#include "own_methods.hpp"
#include "vector_ops.hpp"

namespace stepwise {
namespace {

class Heun final : public FixedStepMethod {
 public:
  Heun()
      : FixedStepMethod({.name = "heun",
                         .family = "Runge-Kutta (explicit)",
                         .source = "stepwise",
                         .description = "Heun's method (explicit trapezoidal rule)",
                         .order = 2,
                         .evaluations_per_step = 2,
                         .stability_function = [](std::complex<double> z) { return 1.0 + z + z * z / 2.0; }}) {}

  void prepare(const OdeSystem& system, const SolveOptions&) override {
    const std::size_t n = system.dimension();
    k1_.assign(n, 0.0);
    k2_.assign(n, 0.0);
    y_pred_.assign(n, 0.0);
  }

  void step(const OdeSystem& system, double t_n, double h, std::span<double> y) override {
    // Predict with forward Euler
    system.derivative(t_n, y, k1_);
    add_scaled(system, y, h, k1_, y_pred_);
    // Correct with the trapezoidal rule
    system.derivative(t_n + h, y_pred_, k2_);
    system.for_each_part([&](std::size_t begin, std::size_t end) {
      for (std::size_t i = begin; i < end; ++i) y[i] += 0.5 * h * (k1_[i] + k2_[i]);
    });
  }

 private:
  std::vector<double> k1_, k2_, y_pred_;
};

}  // namespace

std::unique_ptr<FixedStepMethod> make_heun() { return std::make_unique<Heun>(); }

}  // namespace stepwise
