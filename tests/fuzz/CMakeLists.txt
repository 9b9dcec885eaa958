# The libFuzzer target for the scene reader (-DSTEPWISE_FUZZ=ON, clang only;
# scripts/run-fuzz.sh builds and runs it).  It compiles the reader's sources
# itself with toml++ header-only, so the TOML parser is instrumented too, not
# only our code.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "STEPWISE_FUZZ needs clang (libFuzzer): configure with "
                      "-DCMAKE_CXX_COMPILER=clang++-14, or use scripts/run-fuzz.sh")
endif()

set(particles ${PROJECT_SOURCE_DIR}/systems/particles)
add_executable(fuzz_scene_reader
  scene_reader_fuzz.cpp
  ${particles}/scene_reader.cpp
  ${PROJECT_SOURCE_DIR}/systems/toml_guard.cpp
  ${particles}/scene.cpp
  ${particles}/generators.cpp
  ${particles}/particle_system.cpp
  ${particles}/thread_team.cpp
  ${PROJECT_SOURCE_DIR}/systems/nearest_name.cpp
)
target_include_directories(fuzz_scene_reader PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(fuzz_scene_reader PRIVATE TOML_HEADER_ONLY=1)
set(fuzz_flags -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all)
target_compile_options(fuzz_scene_reader PRIVATE ${fuzz_flags} -fno-omit-frame-pointer -g)
target_link_options(fuzz_scene_reader PRIVATE ${fuzz_flags})
target_link_libraries(fuzz_scene_reader PRIVATE stepwise::ode_system Eigen3::Eigen
                      Threads::Threads stepwise::warnings)

# The ODE-file reader: its sources and toml++ instrumented, muparser (a
# Debian shared library) not.
set(systems ${PROJECT_SOURCE_DIR}/systems)
add_executable(fuzz_ode_file
  ode_file_fuzz.cpp
  ${systems}/ode_file.cpp
  ${systems}/toml_guard.cpp
  ${systems}/reference_problem.cpp
  ${systems}/nearest_name.cpp
)
target_include_directories(fuzz_ode_file PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(fuzz_ode_file PRIVATE TOML_HEADER_ONLY=1)
target_compile_options(fuzz_ode_file PRIVATE ${fuzz_flags} -fno-omit-frame-pointer -g)
target_link_options(fuzz_ode_file PRIVATE ${fuzz_flags})
target_link_libraries(fuzz_ode_file PRIVATE stepwise::ode_system muparser::muparser
                      stepwise::warnings)
