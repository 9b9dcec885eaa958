#pragma once
// J = df/dy by forward differences, for a system given by its equations only
// (an ODE file without [jacobian], a Python function): column j is
//   (f(y + h_j e_j) - f(y)) / h_j,   h_j = sqrt(eps) max(|y_j|, 1),
// the step taken as represented, (y_j + h_j) - y_j.  Each entry is off by
// about h_j |d2f/dy_j2| / 2 + 2 eps |f| / h_j, some 1e-8 relative.  It costs
// n + 1 evaluations of f, counted by the system as derivative evaluations.

#include <algorithm>
#include <cmath>
#include <limits>
#include <span>
#include <vector>

#include "../integrators/ode_system.hpp"

namespace stepwise {

class DifferenceJacobian {
 public:
  explicit DifferenceJacobian(std::size_t n) : shifted_(n), f_at_y_(n), f_shifted_(n) {}

  // J (row-major, n x n) of `system` at (t, y).
  void operator()(const OdeSystem& system, double t, std::span<const double> y,
                  std::span<double> J) {
    const std::size_t n = y.size();
    std::copy(y.begin(), y.end(), shifted_.begin());
    system.derivative(t, y, f_at_y_);
    for (std::size_t j = 0; j < n; ++j) {
      const double h =
          std::sqrt(std::numeric_limits<double>::epsilon()) * std::max(std::abs(y[j]), 1.0);
      shifted_[j] = y[j] + h;
      system.derivative(t, shifted_, f_shifted_);
      shifted_[j] = y[j];
      const double step = (y[j] + h) - y[j];
      for (std::size_t i = 0; i < n; ++i) J[i * n + j] = (f_shifted_[i] - f_at_y_[i]) / step;
    }
  }

 private:
  std::vector<double> shifted_, f_at_y_, f_shifted_;
};

}  // namespace stepwise
