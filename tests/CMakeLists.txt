# One shared Catch2 main; one test program per source folder, so each builds
# alone.  Tests are tagged [unit] (fast, one piece) or [numeric] (orders,
# stability, agreement between methods).
include(Catch)

add_library(stepwise_test_main STATIC main.cpp)
target_link_libraries(stepwise_test_main PUBLIC Catch2::Catch2)

# stepwise_add_test_program(NAME SOURCES... LIBRARIES ...)
function(stepwise_add_test_program name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBRARIES" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE stepwise_test_main stepwise::warnings ${ARG_LIBRARIES})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  # Tests read the example scenes from the source tree
  target_compile_definitions(${name} PRIVATE STEPWISE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  # Each test runs by its name; --warn NoTests fails a name that matches no
  # test (a name with a ';' or an unclosed '[' is split or merged by CMake's
  # lists, and then runs nothing): test names hold neither
  catch_discover_tests(${name} WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}
                       EXTRA_ARGS --warn NoTests
                       PROPERTIES ENVIRONMENT "STEPWISE_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
endfunction()

add_subdirectory(integrators)
add_subdirectory(systems)
add_subdirectory(reference)
add_subdirectory(experiments)
add_subdirectory(report)
add_subdirectory(examples)
if(STEPWISE_PYTHON_MODULE)
  add_subdirectory(python)
endif()
