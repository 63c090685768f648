# The C++ tests build against the *installed* orca (find_package(orca)), the
# way a user's project does, so they check the package as well as the code.
cmake_minimum_required(VERSION 3.22)
project(orca_tests LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
find_program(ORCA_CCACHE ccache)
if(ORCA_CCACHE)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CMAKE_COMMAND} -E env CCACHE_SLOPPINESS=pch_defines,time_macros ${ORCA_CCACHE})
endif()

find_package(orca REQUIRED)
find_package(GTest REQUIRED)
# Pinocchio is the independent reference the tests compare against.
# Boost comes with Pinocchio's wheel, newer than this CMake's FindBoost knows.
set(Boost_NO_WARN_NEW_VERSIONS ON)
find_package(pinocchio REQUIRED)
find_package(example-robot-data REQUIRED)
get_filename_component(ORCA_TEST_ROBOTS_DIR
  "${example-robot-data_DIR}/../../../share/example-robot-data/robots" ABSOLUTE)

enable_testing()
include(GoogleTest)

add_executable(orca_unit_tests
  cpp/test_configuration.cc
  cpp/test_contacts.cc
  cpp/test_cycle_recorder.cc
  cpp/test_control_variable_mapping.cc
  cpp/test_description_limits.cc
  cpp/test_errors.cc
  cpp/test_invalid_input.cc
  cpp/test_joint_limits.cc
  cpp/test_lifecycle.cc
  cpp/test_locomotion.cc
  cpp/test_priorities.cc
  cpp/test_generalized_priorities.cc
  cpp/test_point_contact.cc
  cpp/test_problem.cc
  cpp/test_qp_solver.cc
  cpp/test_reduced_problem.cc
  cpp/test_soft_constraints.cc
  cpp/test_solver_budgets.cc
  cpp/test_command_modes.cc
  cpp/test_runtime.cc
  cpp/test_torque_output.cc
  cpp/test_tasks.cc
  cpp/test_trajectory.cc
  cpp/test_finite_differences.cc
  cpp/test_fuzz_regressions.cc)
target_link_libraries(orca_unit_tests PRIVATE orca::orca GTest::gtest_main)
# The fuzz harnesses' loaders and the inputs kept from them (fuzz/).
target_include_directories(orca_unit_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../fuzz)
target_compile_definitions(orca_unit_tests PRIVATE ORCA_FUZZ_REGRESSIONS="${CMAKE_CURRENT_SOURCE_DIR}/../fuzz/regressions")
target_compile_options(orca_unit_tests PRIVATE -Wall -Wextra)
# GoogleTest, Eigen and orca's public headers parsed once for its twenty-one files.
target_precompile_headers(orca_unit_tests PRIVATE <gtest/gtest.h> <orca/orca.h>)
gtest_discover_tests(orca_unit_tests DISCOVERY_TIMEOUT 60)

# The test files that include Pinocchio (and Coal): references from its own algorithms.
add_executable(orca_pinocchio_tests cpp/test_against_pinocchio.cc cpp/test_collision_avoidance.cc)
target_link_libraries(orca_pinocchio_tests PRIVATE orca::orca pinocchio::pinocchio_default
  pinocchio::pinocchio_parsers pinocchio::pinocchio_collision GTest::gtest_main)
target_compile_definitions(orca_pinocchio_tests PRIVATE ORCA_TEST_ROBOTS_DIR="${ORCA_TEST_ROBOTS_DIR}")
gtest_discover_tests(orca_pinocchio_tests DISCOVERY_TIMEOUT 60)

# The private pieces' own tests, against the same installed library.
add_subdirectory(unit)

# The closed-loop example is a test too: the Panda must reach its target.
add_subdirectory(../examples/cpp examples)
add_test(NAME example_panda_reach COMMAND panda_reach --duration 3.0 --max-final-error 0.001)

# Counts heap allocations with a malloc hook: a binary of its own, and not
# against a sanitized orca (the sanitizers own malloc there).
get_target_property(orca_options orca::orca INTERFACE_COMPILE_OPTIONS)
if(NOT "${orca_options}" MATCHES "sanitize")
  add_executable(orca_allocation_tests cpp/test_allocations.cc)
  target_link_libraries(orca_allocation_tests PRIVATE orca::orca GTest::gtest_main)
  target_compile_definitions(orca_allocation_tests PRIVATE ORCA_EXAMPLES_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../examples")
  gtest_discover_tests(orca_allocation_tests DISCOVERY_TIMEOUT 60)
endif()
