#pragma once
// The second-order view of a system y = [x; v] with x' = v, v' = a(t, x, v):
// a(t, x, v) is the lower half of the same derivative f(t, y), so the physics
// is written once and the split methods (symplectic Euler, velocity Verlet)
// read it through this view.

#include <span>
#include <vector>

#include "ode_system.hpp"

namespace stepwise {

class SecondOrderView {
 public:
  SecondOrderView() = default;
  // Throws MissingCapability when the system is not of the form [x; v].
  explicit SecondOrderView(const OdeSystem& system);

  std::size_t size() const { return m_; }  // m = n / 2
  std::span<double> x(std::span<double> y) const { return y.first(m_); }
  std::span<double> v(std::span<double> y) const { return y.subspan(m_, m_); }

  // a = v'(t, x, v): one derivative evaluation of the system.
  void acceleration(double t, std::span<const double> x, std::span<const double> v,
                    std::span<double> a);

  // Element-wise loops over the velocity or the position half, body(begin,
  // end) with indices into v or x, piece by piece where the system evaluates
  // (OdeSystem::for_each_part)
  template <class Body>
  void for_each_velocity_part(const Body& body) const {
    system_->for_each_part([&](std::size_t begin, std::size_t end) {
      if (end > m_) body(begin > m_ ? begin - m_ : 0, end - m_);
    });
  }
  template <class Body>
  void for_each_position_part(const Body& body) const {
    system_->for_each_part([&](std::size_t begin, std::size_t end) {
      if (begin < m_) body(begin, end < m_ ? end : m_);
    });
  }

 private:
  const OdeSystem* system_ = nullptr;
  std::size_t m_ = 0;
  std::vector<double> y_, dydt_;
};

}  // namespace stepwise
