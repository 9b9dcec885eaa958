# The `stepwise` command line: the only code that knows command-line flags.
# A library (run_command_line), so that a user's program can register its own
# methods and offer every subcommand with them; the program is its main().
add_library(stepwise_cli
  command_line.cpp
  flags.cpp
  listings.cpp
  simulate_command.cpp
  convergence_command.cpp
  stability_command.cpp
  step_limit_command.cpp
  report_command.cpp
  solve_command.cpp
  work_precision_command.cpp
  describe_command.cpp
  plot_command.cpp
  figure_scripts.cpp
)
add_library(stepwise::cli ALIAS stepwise_cli)
target_link_libraries(stepwise_cli
  PUBLIC stepwise::experiments
  PRIVATE CLI11::CLI11 $<BUILD_INTERFACE:stepwise::warnings>)
# `stepwise report` renders figures with the interpreter found at configure time.
target_compile_definitions(stepwise_cli PRIVATE STEPWISE_PYTHON="${STEPWISE_PYTHON}")
add_executable(stepwise main.cpp)
target_link_libraries(stepwise PRIVATE stepwise::cli stepwise::warnings)
# Where the README runs it: build/<preset>/experiments/stepwise
set_target_properties(stepwise PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/experiments)
