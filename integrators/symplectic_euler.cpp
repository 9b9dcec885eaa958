// Symplectic (semi-implicit) Euler on y = [x; v]: velocity first, then the
// position with the new velocity:
//   v_{n+1} = v_n + h a(t_n, x_n, v_n),   x_{n+1} = x_n + h v_{n+1}.
// Order 1.  On x'' = -omega^2 x its step matrix has determinant 1 (area
// preserving): stable iff omega h <= 2, and the energy stays bounded.

#include "own_methods.hpp"
#include "second_order_view.hpp"
#include "vector_ops.hpp"

namespace stepwise {
namespace {

class SymplecticEuler final : public FixedStepMethod {
 public:
  SymplecticEuler()
      : FixedStepMethod({.name = "symplectic-euler",
                         .family = "symplectic",
                         .source = "stepwise",
                         .description = "semi-implicit Euler: new velocity, then position",
                         .order = 1,
                         .needs_second_order = true,
                         .evaluations_per_step = 1,
                         .oscillator_limit = 2.0}) {}  // omega h <= 2, as above

  void prepare(const OdeSystem& system, const SolveOptions&) override {
    view_ = SecondOrderView(system);
    a_n_.assign(view_.size(), 0.0);
  }

  void step(const OdeSystem&, double t_n, double h, std::span<double> y) override {
    const std::span<double> x = view_.x(y), v = view_.v(y);
    // Kick the velocity, then drift the position with it
    view_.acceleration(t_n, x, v, a_n_);
    view_.for_each_velocity_part([&](std::size_t begin, std::size_t end) {
      for (std::size_t i = begin; i < end; ++i) v[i] += h * a_n_[i];
    });
    view_.for_each_position_part([&](std::size_t begin, std::size_t end) {
      for (std::size_t i = begin; i < end; ++i) x[i] += h * v[i];
    });
  }

 private:
  SecondOrderView view_;
  std::vector<double> a_n_;
};

}  // namespace

std::unique_ptr<FixedStepMethod> make_symplectic_euler() {
  return std::make_unique<SymplecticEuler>();
}

}  // namespace stepwise
