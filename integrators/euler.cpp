// Forward Euler: y_{n+1} = y_n + h f(t_n, y_n).  Order 1.  R(z) = 1 + z:
// stable on y' = -k y iff |1 - k h| <= 1; energy grows on any undamped oscillator,
// by the factor 1 + (omega h)^2 per step.
// On y = [x; v] it is exactly the lecture's update:
//   x_{n+1} = x_n + h v_n,   v_{n+1} = v_n + h a_n.

#include "own_methods.hpp"
#include "vector_ops.hpp"

namespace stepwise {
namespace {

class Euler final : public FixedStepMethod {
 public:
  Euler()
      : FixedStepMethod({.name = "euler",
                         .family = "Runge-Kutta (explicit)",
                         .source = "stepwise",
                         .description = "forward Euler, the lecture's update",
                         .order = 1,
                         .evaluations_per_step = 1,
                         .stability_function = [](std::complex<double> z) { return 1.0 + z; }}) {}

  void prepare(const OdeSystem& system, const SolveOptions&) override { f_n_.assign(system.dimension(), 0.0); }

  void step(const OdeSystem& system, double t_n, double h, std::span<double> y) override {
    system.derivative(t_n, y, f_n_);
    add_scaled_in_place(system, y, h, f_n_);
  }

 private:
  std::vector<double> f_n_;
};

}  // namespace

std::unique_ptr<FixedStepMethod> make_euler() { return std::make_unique<Euler>(); }

}  // namespace stepwise
