#include "second_order_view.hpp"

#include <algorithm>

namespace stepwise {

SecondOrderView::SecondOrderView(const OdeSystem& system)
    : system_(&system), m_(system.second_order_size()) {
  if (m_ == 0 || 2 * m_ != system.dimension())
    throw MissingCapability(system.name() + " is not a second-order system y = [x; v]");
  y_.resize(2 * m_);
  dydt_.resize(2 * m_);
}

void SecondOrderView::acceleration(double t, std::span<const double> x, std::span<const double> v,
                                   std::span<double> a) {
  const std::size_t m = m_;
  system_->for_each_part([&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i) y_[i] = i < m ? x[i] : v[i - m];
  });
  system_->derivative(t, y_, dydt_);
  for_each_velocity_part([&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i) a[i] = dydt_[m + i];
  });
}

}  // namespace stepwise
