# Google Benchmark programs: speed is measured here, never in tests.
# One executable per program, so each builds and runs alone.

# The particle system's hot path against a hand-written loop (particle-scene issue).
add_executable(particles_benchmark particles_benchmark.cpp)
target_link_libraries(particles_benchmark
  PRIVATE stepwise::particles stepwise::integrators benchmark::benchmark stepwise::warnings)
target_include_directories(particles_benchmark PRIVATE ${PROJECT_SOURCE_DIR})

# The CVODE and GSL adapters against the raw C calls (reference-solver issue).
add_executable(reference_benchmark reference_benchmark.cpp)
target_link_libraries(reference_benchmark
  PRIVATE stepwise::integrators stepwise::systems benchmark::benchmark stepwise::warnings
          SUNDIALS::cvode SUNDIALS::nvecserial SUNDIALS::sunmatrixdense SUNDIALS::sunlinsoldense
          SUNDIALS::sunnonlinsolfixedpoint GSL::gsl)
target_include_directories(reference_benchmark PRIVATE ${PROJECT_SOURCE_DIR})

# The linear algebra of stiff solvers as scenes grow (hard-cases issue).
add_executable(stiff_scale_benchmark stiff_scale_benchmark.cpp stiffness_sweep.cpp)
target_link_libraries(stiff_scale_benchmark
  PRIVATE stepwise::particles stepwise::integrators stepwise::experiments benchmark::benchmark
          stepwise::warnings)
target_include_directories(stiff_scale_benchmark PRIVATE ${PROJECT_SOURCE_DIR})
