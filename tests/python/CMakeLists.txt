# The Python module's tests (pytest), against the built module and program.
add_test(NAME "import stepwise: every function, results equal to the command line's, errors, Ctrl-C"
         COMMAND ${STEPWISE_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/run_pytest.py)
set_tests_properties(
  "import stepwise: every function, results equal to the command line's, errors, Ctrl-C"
  PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 900 LABELS python
  ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;STEPWISE_BINARY=$<TARGET_FILE:stepwise>;MPLBACKEND=Agg")
# The notebooks import the module in a Jupyter kernel (python3-ipykernel), run by nbclient
add_test(NAME "the notebooks of examples/notebooks/ run headless, every cell without error"
         COMMAND ${STEPWISE_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/notebooks_check.py
                 --source ${PROJECT_SOURCE_DIR})
set_tests_properties(
  "the notebooks of examples/notebooks/ run headless, every cell without error"
  PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 900 LABELS python
  ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;MPLBACKEND=Agg;PYDEVD_DISABLE_FILE_VALIDATION=1")
