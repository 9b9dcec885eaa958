# Particle systems and their scene files (see the particle-scene issue): state
# views, one header per effect, the system that composes them, the scene
# reader and its generators.
add_library(stepwise_particles
  scene.cpp
  particle_system.cpp
  generators.cpp
  scene_reader.cpp
  scene_warnings.cpp
  thread_team.cpp
)
add_library(stepwise::particles ALIAS stepwise_particles)
target_link_libraries(stepwise_particles
  PUBLIC stepwise::ode_system Eigen3::Eigen Threads::Threads
  PRIVATE stepwise::system_support tomlplusplus::tomlplusplus $<BUILD_INTERFACE:stepwise::warnings>)
# The threaded spring sums keep the bits of one thread only if no compiler
# fuses a product into an add (FMA) on one path and not the other
target_compile_options(stepwise_particles PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:-ffp-contract=off>)
