# Tests of the particle systems and scene files (particle-scene issue), and of
# `stepwise simulate` (run through its library entry and through the binary).
stepwise_add_test_program(test_particles
  SOURCES
    forces_test.cpp
    broad_phase_test.cpp
    particle_system_test.cpp
    jacobian_test.cpp
    implicit_cloth_test.cpp
    scene_reader_test.cpp
    toml_guard_test.cpp
    generators_test.cpp
    threads_test.cpp
    simulate_test.cpp
    allocation_count.cpp  # malloc, calloc and realloc, counted
    ../../experiments/run_stepwise.cpp  # running `stepwise` as a child (shared with test_cli)
  LIBRARIES stepwise::particles stepwise::integrators stepwise::experiments)
target_compile_definitions(test_particles PRIVATE STEPWISE_BINARY="$<TARGET_FILE:stepwise>")
# threads_test.cpp sums springs through effects.hpp as the library does:
# without FMA contraction (systems/particles/CMakeLists.txt)
target_compile_options(test_particles PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:-ffp-contract=off>)
add_dependencies(test_particles stepwise)
