# What every reader of users' files shares: the guard in front of toml++ and
# the nearest known name for a misspelt one.
add_library(stepwise_system_support nearest_name.cpp toml_guard.cpp)
add_library(stepwise::system_support ALIAS stepwise_system_support)
target_link_libraries(stepwise_system_support
  PUBLIC stepwise::ode_system PRIVATE $<BUILD_INTERFACE:stepwise::warnings>)

# The lab's WebAssembly build (experiments/lab/) takes the particle scenes
# only: no muparser, so no ODE files.
if(EMSCRIPTEN)
  add_subdirectory(particles)
  return()
endif()

# Reference problems with exact solutions, and users' ODE files; they see only
# the ODE-system interface.
add_library(stepwise_systems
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
  PUBLIC stepwise::ode_system stepwise::system_support
  PRIVATE $<BUILD_INTERFACE:stepwise::warnings> tomlplusplus::tomlplusplus muparser::muparser)

add_subdirectory(particles)
