// Explicit midpoint: k1 = f(t_n, y_n),  k2 = f(t_n + h/2, y_n + h/2 k1),
//   y_{n+1} = y_n + h k2.
// Order 2.  R(z) = 1 + z + z^2/2: on the real axis stable for -2 <= z <= 0.

#include "own_methods.hpp"
#include "vector_ops.hpp"

namespace stepwise {
namespace {

class Midpoint final : public FixedStepMethod {
 public:
  Midpoint()
      : FixedStepMethod({.name = "midpoint",
                         .family = "Runge-Kutta (explicit)",
                         .source = "stepwise",
                         .description = "explicit midpoint rule",
                         .order = 2,
                         .evaluations_per_step = 2,
                         .stability_function = [](std::complex<double> z) { return 1.0 + z + z * z / 2.0; }}) {}

  void prepare(const OdeSystem& system, const SolveOptions&) override {
    const std::size_t n = system.dimension();
    k1_.assign(n, 0.0);
    k2_.assign(n, 0.0);
    y_mid_.assign(n, 0.0);
  }

  void step(const OdeSystem& system, double t_n, double h, std::span<double> y) override {
    system.derivative(t_n, y, k1_);
    // Half a step to the midpoint, then the full step with its slope
    add_scaled(system, y, 0.5 * h, k1_, y_mid_);
    system.derivative(t_n + 0.5 * h, y_mid_, k2_);
    add_scaled_in_place(system, y, h, k2_);
  }

 private:
  std::vector<double> k1_, k2_, y_mid_;
};

}  // namespace

std::unique_ptr<FixedStepMethod> make_midpoint() { return std::make_unique<Midpoint>(); }

}  // namespace stepwise
