# libFuzzer harnesses for the configuration and URDF loaders, built with
# clang against the library's sources (scripts/fuzz.sh configures and runs
# them). Not part of the tests: their regression inputs are, through
# tests/cpp/test_fuzz_regressions.cc.
cmake_minimum_required(VERSION 3.22)
project(orca_fuzz LANGUAGES CXX)

set(ORCA_SANITIZE ON CACHE BOOL "" FORCE)
include(${CMAKE_CURRENT_SOURCE_DIR}/../cmake/CmeelPrefix.cmake)
orca_add_cmeel_prefix() # for ORCA_CMEEL_PREFIX_USED, the run path below
add_subdirectory(${CMAKE_CURRENT_SOURCE_DIR}/.. orca)
# The library is instrumented for coverage; each harness brings libFuzzer's main.
target_compile_options(orca PRIVATE -fsanitize=fuzzer-no-link)

foreach(harness configuration urdf)
  add_executable(fuzz_${harness} fuzz_${harness}.cc)
  target_link_libraries(fuzz_${harness} PRIVATE orca::orca)
  target_compile_options(fuzz_${harness} PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_${harness} PRIVATE -fsanitize=fuzzer)
  # Found at run time beside Pinocchio in the wheels' lib directory.
  set_target_properties(fuzz_${harness} PROPERTIES BUILD_RPATH "${ORCA_CMEEL_PREFIX_USED}/lib")
endforeach()
