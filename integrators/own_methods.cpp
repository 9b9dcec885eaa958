#include "own_methods.hpp"

namespace stepwise {

std::vector<MethodEntry> own_method_entries() {
  return {
      method_entry(make_euler),
      method_entry(make_symplectic_euler),
      method_entry(make_midpoint),
      method_entry(make_heun),
      method_entry(make_rk4),
      method_entry(make_verlet),
      method_entry(make_dopri5),
      method_entry(make_backward_euler),
      method_entry(make_implicit_midpoint),
      method_entry(make_trapezoidal),
      method_entry(make_linearized_backward_euler),
  };
}

}  // namespace stepwise
