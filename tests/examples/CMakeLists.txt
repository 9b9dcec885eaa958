# The installed package, as a user meets it: `cmake --install` into a fresh
# prefix, every public header compiled alone, both examples configured with
# only find_package(stepwise), built with this build's compiler and flags,
# and run (run_examples.cmake).
add_test(NAME "the installed package: every public header compiles alone, both examples build and run"
         COMMAND ${CMAKE_COMMAND}
                 -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/work -DGENERATOR=${CMAKE_GENERATOR}
                 -DCXX=${CMAKE_CXX_COMPILER} -DCXX_FLAGS=${CMAKE_CXX_FLAGS}
                 -DLINKER_FLAGS=${CMAKE_EXE_LINKER_FLAGS}
                 -DPYTHON=${STEPWISE_PYTHON} -DPYTHON_SITE=${STEPWISE_PYTHON_SITE}
                 -DPYTHON_MODULE=${STEPWISE_PYTHON_MODULE}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/run_examples.cmake)
set_tests_properties(
  "the installed package: every public header compiles alone, both examples build and run"
  PROPERTIES TIMEOUT 1200 LABELS package)
