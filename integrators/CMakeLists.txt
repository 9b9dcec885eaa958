# Our own methods: they know only the ODE-system interface.
add_library(stepwise_own_methods
  solve_support.cpp
  output_cursor.cpp
  second_order_view.cpp
  fixed_step_method.cpp
  embedded_pair_method.cpp
  euler.cpp
  symplectic_euler.cpp
  midpoint.cpp
  heun.cpp
  rk4.cpp
  verlet.cpp
  dopri5.cpp
  linear/block_rows.cpp
  linear/sparse_rows.cpp
  linear/bicgstab.cpp
  linear/conjugate_gradient.cpp
  linear/algebraic_multigrid.cpp
  linear/block_cholesky.cpp
  linear/shifted_linear_solver.cpp
  implicit_stage.cpp
  backward_euler.cpp
  implicit_midpoint.cpp
  trapezoidal.cpp
  linearized_backward_euler.cpp
  own_methods.cpp
)
add_library(stepwise::own_methods ALIAS stepwise_own_methods)
target_link_libraries(stepwise_own_methods
  PUBLIC stepwise::ode_system
  PRIVATE $<BUILD_INTERFACE:stepwise::warnings> Eigen3::Eigen)
# The products by rows keep the bits of one thread, and of Eigen's product,
# only if no compiler fuses a product into an add (FMA) on one path and not
# the other (as for the particles' threaded sums)
set_source_files_properties(linear/sparse_rows.cpp PROPERTIES
  COMPILE_OPTIONS "$<$<CXX_COMPILER_ID:GNU,Clang>:-ffp-contract=off>")

# The lab's WebAssembly build (experiments/lab/) takes our own methods only:
# no exact rationals (GMP), no SUNDIALS, no GSL.
if(EMSCRIPTEN)
  return()
endif()

# Methods given by their coefficients (Butcher tables, multistep formulas)
# and their theory in exact rationals (GMP).
add_library(stepwise_tableau
  tableau/method_formula.cpp
  tableau/order_conditions.cpp
  tableau/stability_polynomial.cpp
  tableau/multistep_theory.cpp
  tableau/runge_kutta_methods.cpp
  tableau/multistep_method.cpp
  tableau/formula_methods.cpp
  tableau/builtin_formulas.cpp
)
add_library(stepwise::tableau ALIAS stepwise_tableau)
target_link_libraries(stepwise_tableau
  PUBLIC stepwise::own_methods
  PRIVATE $<BUILD_INTERFACE:stepwise::warnings> Eigen3::Eigen gmpxx gmp)

# SUNDIALS and GSL behind the same interface.
add_subdirectory(reference)

# One registry of every method by name: stepwise::integrators is every
# method, ours and the libraries', chosen by name.
add_library(stepwise_integrators registry.cpp)
add_library(stepwise::integrators ALIAS stepwise_integrators)
target_link_libraries(stepwise_integrators
  PUBLIC stepwise::own_methods stepwise::tableau stepwise::reference
  PRIVATE $<BUILD_INTERFACE:stepwise::warnings>)
