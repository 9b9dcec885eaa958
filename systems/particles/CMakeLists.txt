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
