# Reference problems with exact solutions, and users' ODE files; they see only
# the ODE-system interface.
add_library(stepwise_systems
  nearest_name.cpp
  toml_guard.cpp
  ode_file.cpp
  reference_problem.cpp
  dahlquist.cpp
  complex_dahlquist.cpp
  oscillator.cpp
  damped_oscillator.cpp
  projectile.cpp
  kepler.cpp
  arenstorf.cpp
  pleiades.cpp
  van_der_pol.cpp
  robertson.cpp
  hires.cpp
  problem_registry.cpp
)
add_library(stepwise::systems ALIAS stepwise_systems)
target_link_libraries(stepwise_systems
  PUBLIC stepwise::ode_system
  PRIVATE $<BUILD_INTERFACE:stepwise::warnings> tomlplusplus::tomlplusplus muparser::muparser)

add_subdirectory(particles)
