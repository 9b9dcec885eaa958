# A user's own system, built against an installed stepwise: the
# Lotka-Volterra equations as a reference problem, run through the
# work-precision experiment with three methods.
#   cmake -S examples/user_system -B build/user_system -DCMAKE_PREFIX_PATH=PREFIX
#   cmake --build build/user_system && build/user_system/lotka_volterra_cost
cmake_minimum_required(VERSION 3.25)
project(stepwise_user_system LANGUAGES CXX)

find_package(stepwise 0.3 REQUIRED)

add_executable(lotka_volterra_cost lotka_volterra_cost.cpp lotka_volterra.cpp)
target_link_libraries(lotka_volterra_cost PRIVATE stepwise::experiments)
