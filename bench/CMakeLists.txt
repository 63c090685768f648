# Benchmarks: built against the installed orca, never run as tests.
cmake_minimum_required(VERSION 3.22)
project(orca_bench LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

find_package(orca REQUIRED)
# Boost comes with Pinocchio's wheel, newer than this CMake's FindBoost knows.
set(Boost_NO_WARN_NEW_VERSIONS ON)
# Pinocchio simulates the robot so that the state moves as in a real loop.
find_package(pinocchio REQUIRED)

add_executable(bench_controller bench_controller.cc)
target_include_directories(bench_controller PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../examples/cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/../tests/cpp)
target_link_libraries(bench_controller PRIVATE orca::orca pinocchio::pinocchio_default pinocchio::pinocchio_parsers)
target_compile_definitions(bench_controller PRIVATE ORCA_EXAMPLES_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../examples")

# TSID side by side (bench/build-tsid.sh builds it; make bench TSID=1).
option(ORCA_BENCH_TSID "Also run the scenarios with TSID" OFF)
if(ORCA_BENCH_TSID)
  find_package(tsid REQUIRED)
  target_compile_definitions(bench_controller PRIVATE ORCA_BENCH_TSID)
  target_link_libraries(bench_controller PRIVATE tsid::tsid)
endif()
