#pragma once
// The few vector updates the explicit methods are made of, on contiguous doubles.

#include <cstddef>
#include <span>

#include "ode_system.hpp"

namespace stepwise {

// out = y + h * k
inline void add_scaled(std::span<const double> y, double h, std::span<const double> k,
                       std::span<double> out) {
  for (std::size_t i = 0; i < y.size(); ++i) out[i] = y[i] + h * k[i];
}

// y += h * k
inline void add_scaled_in_place(std::span<double> y, double h, std::span<const double> k) {
  for (std::size_t i = 0; i < y.size(); ++i) y[i] += h * k[i];
}

// The same two, piece by piece on the threads that evaluate the system's
// derivative (OdeSystem::for_each_part): the same bits, and the state
// mostly stays in the cache of the core that computed it
inline void add_scaled(const OdeSystem& system, std::span<const double> y, double h,
                       std::span<const double> k, std::span<double> out) {
  system.for_each_part([&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i) out[i] = y[i] + h * k[i];
  });
}
inline void add_scaled_in_place(const OdeSystem& system, std::span<double> y, double h,
                                std::span<const double> k) {
  system.for_each_part([&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i) y[i] += h * k[i];
  });
}

}  // namespace stepwise
