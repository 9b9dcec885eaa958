// Velocity Verlet on y = [x; v]:
//   v_{n+1/2} = v_n + h/2 a_n,
//   x_{n+1}   = x_n + h v_{n+1/2},
//   a_{n+1}   = a(t_{n+1}, x_{n+1}, v*),  v* = v_{n+1/2} + h/2 a_n = v_n + h a_n,
//   v_{n+1}   = v_{n+1/2} + h/2 a_{n+1}.
// Order 2, symplectic and time-reversible when a depends on x alone; then
// stable on x'' = -omega^2 x iff omega h <= 2.  For velocity-dependent forces
// (dampers) the Euler-predicted v* keeps the local error O(h^3), so the order
// stays 2.  One derivative evaluation per step: a_{n+1} is the next step's a_n.

#include "own_methods.hpp"
#include "second_order_view.hpp"
#include "vector_ops.hpp"

namespace stepwise {
namespace {

class Verlet final : public FixedStepMethod {
 public:
  Verlet()
      : FixedStepMethod({.name = "verlet",
                         .family = "symplectic",
                         .source = "stepwise",
                         .description = "velocity Verlet (kick-drift-kick)",
                         .order = 2,
                         .needs_second_order = true,
                         .evaluations_per_step = 1,
                         .step_note = "a_n is carried from the previous step; the first step "
                                      "costs one extra evaluation",
                         .oscillator_limit = 2.0}) {}  // omega h <= 2, as above

  void prepare(const OdeSystem& system, const SolveOptions&) override {
    view_ = SecondOrderView(system);
    a_n_.assign(view_.size(), 0.0);
    v_star_.assign(view_.size(), 0.0);
    have_a_n_ = false;
  }

  void step(const OdeSystem&, double t_n, double h, std::span<double> y) override {
    const std::span<double> x = view_.x(y), v = view_.v(y);
    if (!have_a_n_) view_.acceleration(t_n, x, v, a_n_);
    // Half kick, drift, then the acceleration at the new position
    view_.for_each_velocity_part([&](std::size_t begin, std::size_t end) {
      for (std::size_t i = begin; i < end; ++i) v[i] += 0.5 * h * a_n_[i];
    });
    view_.for_each_position_part([&](std::size_t begin, std::size_t end) {
      for (std::size_t i = begin; i < end; ++i) x[i] += h * v[i];
    });
    view_.for_each_velocity_part([&](std::size_t begin, std::size_t end) {
      for (std::size_t i = begin; i < end; ++i) v_star_[i] = v[i] + 0.5 * h * a_n_[i];
    });
    view_.acceleration(t_n + h, x, v_star_, a_n_);
    // Second half kick with a_{n+1}
    view_.for_each_velocity_part([&](std::size_t begin, std::size_t end) {
      for (std::size_t i = begin; i < end; ++i) v[i] += 0.5 * h * a_n_[i];
    });
    have_a_n_ = true;
  }

 private:
  SecondOrderView view_;
  std::vector<double> a_n_, v_star_;
  bool have_a_n_ = false;
};

}  // namespace

std::unique_ptr<FixedStepMethod> make_verlet() { return std::make_unique<Verlet>(); }

}  // namespace stepwise
