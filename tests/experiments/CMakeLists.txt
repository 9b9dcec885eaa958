stepwise_add_test_program(test_experiments
  SOURCES
    order_fit_test.cpp
    convergence_test.cpp
    stability_test.cpp
    stability_region_test.cpp
    step_limit_test.cpp
    hard_cases_test.cpp
    scene_case_test.cpp
    output_files_test.cpp
    player_test.cpp
    registered_method_test.cpp
    method_files_test.cpp
    ode_files_test.cpp
    lab_session_test.cpp
  LIBRARIES stepwise::experiments stepwise_lab_session)

# The `stepwise` program itself, run as a child process: bad input, interrupts.
stepwise_add_test_program(test_cli
  SOURCES
    run_stepwise.cpp
    cli_errors_test.cpp
    interrupt_test.cpp
    step_control_test.cpp
    method_file_cli_test.cpp
    ode_file_cli_test.cpp
  LIBRARIES)
target_compile_definitions(test_cli PRIVATE STEPWISE_BINARY="$<TARGET_FILE:stepwise>"
                           STEPWISE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(test_cli stepwise)
