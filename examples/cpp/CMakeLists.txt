# A C++ project using orca: find_package(orca) and link orca::orca.
# Configure with  -DCMAKE_PREFIX_PATH="$(python -m orca --cmake-prefix-path)".
cmake_minimum_required(VERSION 3.22)
project(orca_examples LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

find_package(orca REQUIRED)
# The example simulates the robot with Pinocchio's forward dynamics.
# Boost comes with Pinocchio's wheel, newer than this CMake's FindBoost knows.
set(Boost_NO_WARN_NEW_VERSIONS ON)
find_package(pinocchio REQUIRED)

add_executable(panda_reach panda_reach.cc)
target_link_libraries(panda_reach PRIVATE orca::orca pinocchio::pinocchio_default pinocchio::pinocchio_parsers)
