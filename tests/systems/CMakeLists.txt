stepwise_add_test_program(test_systems
  SOURCES
    reference_problems_test.cpp
    ode_file_test.cpp
  LIBRARIES stepwise::systems)

add_subdirectory(particles)
