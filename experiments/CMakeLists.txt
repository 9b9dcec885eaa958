# The experiments join integrators and systems; `stepwise` is their command line.
configure_file(version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/version.hpp @ONLY)

add_library(stepwise_experiments
  output/output_files.cpp
  output/interrupts.cpp
  output/text_table.cpp
  output/progress.cpp
  output/player.cpp
  request.cpp
  method_file.cpp
  describe.cpp
  significant_digits.cpp
  work_precision.cpp
  simulate.cpp
  order_fit.cpp
  convergence.cpp
  scene_case.cpp
  stability.cpp
  problem_stability.cpp
  stability_region.cpp
  stiffest_modes.cpp
  step_limit.cpp
  reference_state.cpp
  solve.cpp
  data_paths.cpp
  testing.cpp
  report_suite.cpp
)
add_library(stepwise::experiments ALIAS stepwise_experiments)
target_include_directories(stepwise_experiments PRIVATE ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(stepwise_experiments
  PUBLIC stepwise::integrators stepwise::systems stepwise::particles
  PRIVATE $<BUILD_INTERFACE:stepwise::warnings> Eigen3::Eigen $<BUILD_INTERFACE:Spectra::Spectra>
          $<BUILD_INTERFACE:nlohmann_json::nlohmann_json> tomlplusplus::tomlplusplus gmpxx gmp)
# The player's template, the figure scripts and the example scenes are read at
# run time: installed beside the program, else from this source tree (data_paths.hpp).
set_source_files_properties(data_paths.cpp PROPERTIES COMPILE_DEFINITIONS
  "STEPWISE_SOURCE_REPORT_DIR=\"${PROJECT_SOURCE_DIR}/report\";STEPWISE_SOURCE_SCENE_DIR=\"${CMAKE_CURRENT_SOURCE_DIR}/scenes\";STEPWISE_SOURCE_METHOD_DIR=\"${PROJECT_SOURCE_DIR}/integrators/methods\";STEPWISE_SOURCE_ODE_DIR=\"${PROJECT_SOURCE_DIR}/systems/odes\";STEPWISE_INSTALL_DATA_DIR=\"${CMAKE_INSTALL_FULL_DATADIR}/stepwise\"")

add_subdirectory(cli)

if(STEPWISE_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
