# A user's own method, built against an installed stepwise: Ralston's
# second-order Runge-Kutta method, registered and then run by the
# experiments like the built-in methods.
#   cmake -S examples/user_method -B build/user_method -DCMAKE_PREFIX_PATH=PREFIX
#   cmake --build build/user_method && ctest --test-dir build/user_method
cmake_minimum_required(VERSION 3.25)
project(stepwise_user_method LANGUAGES CXX)

find_package(stepwise 0.3 REQUIRED)
find_package(Catch2 2.13 REQUIRED)

# The method, in a library of its own for the three programs below
add_library(ralston STATIC ralston.cpp)
target_link_libraries(ralston PUBLIC stepwise::integrators)

# Ralston beside rk4 and cvode:adams: orders on Kepler's orbit, and error
# against cost; tables and provenance into the folder given (default ralston_out)
add_executable(compare_ralston compare_ralston.cpp)
target_link_libraries(compare_ralston PRIVATE ralston stepwise::experiments)

# The stepwise command line with Ralston in every subcommand
add_executable(my_stepwise my_stepwise.cpp)
target_link_libraries(my_stepwise PRIVATE ralston stepwise::cli)

# A Catch2 test of its order and its real-axis stability threshold
add_executable(ralston_test ralston_test.cpp)
target_link_libraries(ralston_test PRIVATE ralston stepwise::experiments Catch2::Catch2)
enable_testing()
add_test(NAME ralston_test COMMAND ralston_test)
