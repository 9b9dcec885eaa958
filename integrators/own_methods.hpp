#pragma once
// Factories of stepwise's own methods; each is defined in the file named after it.

#include <memory>
#include <vector>

#include "fixed_step_method.hpp"
#include "integrator.hpp"
#include "registry.hpp"

namespace stepwise {

std::unique_ptr<FixedStepMethod> make_euler();                      // euler.cpp
std::unique_ptr<FixedStepMethod> make_symplectic_euler();           // symplectic_euler.cpp
std::unique_ptr<FixedStepMethod> make_midpoint();                   // midpoint.cpp
std::unique_ptr<FixedStepMethod> make_heun();                       // heun.cpp
std::unique_ptr<FixedStepMethod> make_rk4();                        // rk4.cpp
std::unique_ptr<FixedStepMethod> make_verlet();                     // verlet.cpp
std::unique_ptr<Integrator> make_dopri5();                          // dopri5.cpp
std::unique_ptr<FixedStepMethod> make_backward_euler();             // backward_euler.cpp
std::unique_ptr<FixedStepMethod> make_implicit_midpoint();          // implicit_midpoint.cpp
std::unique_ptr<FixedStepMethod> make_trapezoidal();                // trapezoidal.cpp
std::unique_ptr<FixedStepMethod> make_linearized_backward_euler();  // linearized_backward_euler.cpp

// All of them, in listing order: the registry's first entries, and the
// methods of a build without the reference libraries (the lab's).
std::vector<MethodEntry> own_method_entries();  // own_methods.cpp

}  // namespace stepwise
