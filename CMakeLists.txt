cmake_minimum_required(VERSION 3.25)
project(stepwise VERSION 0.3.0 LANGUAGES CXX)

# Configure with a preset (CMakePresets.json): release, debug or asan.
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# The libraries are installed for users to link, into programs or modules
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
include(GNUInstallDirs)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(STEPWISE_BENCHMARKS "Build the Google Benchmark programs" ON)
option(STEPWISE_TESTS "Build the test suite" ON)
option(STEPWISE_FUZZ "Build the libFuzzer targets for the readers of user files (clang)" OFF)

if(EMSCRIPTEN)
  # The lab's WebAssembly build (experiments/lab/, started by the native
  # build or the wasm preset): our own methods and the particle scenes only,
  # with Debian's header-only Eigen and toml++.
  include(experiments/lab/wasm_dependencies.cmake)
else()
  # Every dependency is a Debian 12 package found through its imported target.
  find_package(Eigen3 3.4 REQUIRED NO_MODULE)
  find_package(Threads REQUIRED)  # the particle system's thread team
  find_package(SUNDIALS 6.4 REQUIRED)
  find_package(GSL 2.7 REQUIRED)
  find_package(tomlplusplus 3.3 REQUIRED)
  find_package(CLI11 REQUIRED)
  find_package(Spectra 1.0 REQUIRED)  # header-only, used inside experiments/ only
  find_package(nlohmann_json 3.11 REQUIRED)  # header-only, likewise
  find_package(muparser 2.3 REQUIRED)  # the expressions of ODE files (libmuparser-dev)
  # GMP's C++ interface (Debian's libgmp-dev), the exact rationals of the method
  # theory; it has no CMake package, so it is checked here and linked by name
  find_path(STEPWISE_GMPXX_HEADER gmpxx.h)
  find_library(STEPWISE_GMPXX gmpxx)
  find_library(STEPWISE_GMP gmp)
  if(NOT STEPWISE_GMPXX_HEADER OR NOT STEPWISE_GMPXX OR NOT STEPWISE_GMP)
    message(FATAL_ERROR "GMP with its C++ interface is missing: apt-get install libgmp-dev")
  endif()
  if(STEPWISE_TESTS)
    find_package(Catch2 2.13 REQUIRED)
  endif()
  if(STEPWISE_BENCHMARKS)
    find_package(benchmark REQUIRED)
  endif()

  # The interpreter that renders figures: Debian's, which has matplotlib.
  find_program(STEPWISE_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
  if(NOT STEPWISE_PYTHON)
    find_program(STEPWISE_PYTHON NAMES python3)
  endif()
  # The Python module (experiments/python/), for that same interpreter: on when
  # pybind11 (Debian's pybind11-dev) and Python's headers are there.
  set(Python3_EXECUTABLE ${STEPWISE_PYTHON})
  find_package(Python3 COMPONENTS Interpreter Development.Module)
  set(PYBIND11_FINDPYTHON ON)
  find_package(pybind11 2.10 CONFIG QUIET)
  if(pybind11_FOUND AND Python3_Development.Module_FOUND)
    set(stepwise_python_default ON)
  else()
    set(stepwise_python_default OFF)
  endif()
  option(STEPWISE_PYTHON_MODULE "Build the Python module (pybind11)" ${stepwise_python_default})
  if(STEPWISE_PYTHON_MODULE AND NOT pybind11_FOUND)
    message(FATAL_ERROR "STEPWISE_PYTHON_MODULE needs pybind11: apt-get install pybind11-dev")
  endif()
endif()

# Warnings every target links.
add_library(stepwise_warnings INTERFACE)
add_library(stepwise::warnings ALIAS stepwise_warnings)
# Designated initializers leave the members they omit at their defaults on
# purpose, so -Wmissing-field-initializers (part of -Wextra) is off.
target_compile_options(stepwise_warnings INTERFACE -Wall -Wextra -Wpedantic
                       -Wno-missing-field-initializers)

# The ODE-system interface: the one header of integrators/ that systems/ sees.
add_library(stepwise_ode_system INTERFACE)
add_library(stepwise::ode_system ALIAS stepwise_ode_system)
# Built, every file includes from the source root ("integrators/..."); installed,
# the public headers sit under include/stepwise/ and include each other by
# relative paths, so users write #include <stepwise/integrators/registry.hpp>.
target_compile_features(stepwise_ode_system INTERFACE cxx_std_20)
target_include_directories(stepwise_ode_system INTERFACE
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)

add_subdirectory(integrators)
add_subdirectory(systems)
if(EMSCRIPTEN)
  add_subdirectory(experiments/lab)
  return()
endif()
add_subdirectory(experiments)
add_subdirectory(experiments/lab)
if(STEPWISE_PYTHON_MODULE)
  add_subdirectory(experiments/python)
endif()

# cmake --install: the public headers, the libraries and their CMake package
# (find_package(stepwise 0.3) and stepwise::integrators, stepwise::systems,
# stepwise::experiments, stepwise::cli), the program, the figure scripts and
# the example scenes.
set(stepwise_public_headers
  integrators/ode_system.hpp integrators/usage_error.hpp integrators/integrator.hpp
  integrators/fixed_step_method.hpp integrators/embedded_pair_method.hpp integrators/registry.hpp
  integrators/tableau/method_formula.hpp integrators/tableau/formula_methods.hpp
  systems/reference_problem.hpp systems/problem_registry.hpp systems/ode_file.hpp
  systems/particles/scene.hpp systems/particles/scene_reader.hpp systems/particles/particle_system.hpp
  experiments/request.hpp experiments/reference_state.hpp experiments/order_fit.hpp
  experiments/convergence.hpp experiments/stability.hpp experiments/stability_region.hpp
  experiments/step_limit.hpp experiments/work_precision.hpp experiments/simulate.hpp
  experiments/scene_case.hpp experiments/solve.hpp experiments/output/output_files.hpp
  experiments/cli/command_line.hpp)
foreach(header IN LISTS stepwise_public_headers)
  get_filename_component(folder ${header} DIRECTORY)
  install(FILES ${header} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/stepwise/${folder})
endforeach()
# Its includes are written from the source root, which is include/stepwise installed
install(FILES experiments/testing.hpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/stepwise)

set_target_properties(stepwise_own_methods PROPERTIES EXPORT_NAME own_methods)
set_target_properties(stepwise_tableau PROPERTIES EXPORT_NAME tableau)
set_target_properties(stepwise_reference PROPERTIES EXPORT_NAME reference)
set_target_properties(stepwise_integrators PROPERTIES EXPORT_NAME integrators)
set_target_properties(stepwise_ode_system PROPERTIES EXPORT_NAME ode_system)
set_target_properties(stepwise_system_support PROPERTIES EXPORT_NAME system_support)
set_target_properties(stepwise_systems PROPERTIES EXPORT_NAME systems)
set_target_properties(stepwise_particles PROPERTIES EXPORT_NAME particles)
set_target_properties(stepwise_experiments PROPERTIES EXPORT_NAME experiments)
set_target_properties(stepwise_cli PROPERTIES EXPORT_NAME cli)
install(TARGETS stepwise_ode_system stepwise_own_methods stepwise_tableau stepwise_reference stepwise_integrators
                stepwise_system_support stepwise_systems stepwise_particles stepwise_experiments stepwise_cli
        EXPORT stepwiseTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS stepwise RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(EXPORT stepwiseTargets NAMESPACE stepwise::
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/stepwise)
include(CMakePackageConfigHelpers)
file(CONFIGURE OUTPUT ${PROJECT_BINARY_DIR}/stepwiseConfig.cmake @ONLY CONTENT [=[
# stepwise @PROJECT_VERSION@: find_package(stepwise 0.3 REQUIRED), then link
# stepwise::integrators (every method by name), stepwise::systems (reference
# problems), stepwise::particles (scenes), stepwise::experiments (the
# experiments) or stepwise::cli (the command line as run_command_line).
include(CMakeFindDependencyMacro)
find_dependency(Eigen3 3.4 NO_MODULE)
find_dependency(Threads)
find_dependency(SUNDIALS 6.4)
find_dependency(GSL 2.7)
find_dependency(tomlplusplus 3.3)
find_dependency(muparser 2.3)
find_dependency(CLI11)
include("${CMAKE_CURRENT_LIST_DIR}/stepwiseTargets.cmake")
]=])
write_basic_package_version_file(${PROJECT_BINARY_DIR}/stepwiseConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/stepwiseConfig.cmake ${PROJECT_BINARY_DIR}/stepwiseConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/stepwise)
install(DIRECTORY report/ DESTINATION ${CMAKE_INSTALL_DATADIR}/stepwise/report
        FILES_MATCHING PATTERN "*.py" PATTERN "*.html" PATTERN "out" EXCLUDE
        PATTERN "images" EXCLUDE PATTERN "__pycache__" EXCLUDE)
install(DIRECTORY experiments/scenes/ DESTINATION ${CMAKE_INSTALL_DATADIR}/stepwise/scenes)
install(DIRECTORY integrators/methods/ DESTINATION ${CMAKE_INSTALL_DATADIR}/stepwise/methods)
install(DIRECTORY systems/odes/ DESTINATION ${CMAKE_INSTALL_DATADIR}/stepwise/odes)
if(STEPWISE_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(STEPWISE_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
