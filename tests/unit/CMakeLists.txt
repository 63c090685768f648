# Unit tests of the library's private pieces (src/): they include src/ and
# link the installed liborca, whose symbols they call, compiled as its dense
# sources are.
add_executable(orca_private_tests
  test_active_set_guess.cc
  test_add_gram.cc
  test_cholesky.cc
  test_equality_partition.cc
  test_generalized_projectors.cc
  test_held_levels.cc
  test_qp_assembler.cc)
target_include_directories(orca_private_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../../src)
target_link_libraries(orca_private_tests PRIVATE orca::orca GTest::gtest_main)
target_compile_options(orca_private_tests PRIVATE -Wall -Wextra)
if(orca_NATIVE_ARITHMETIC)
  # The private classes hold Eigen objects: the same alignment as the library's.
  target_compile_options(orca_private_tests PRIVATE -mavx2 -mfma)
  target_compile_definitions(orca_private_tests PRIVATE EIGEN_MAX_ALIGN_BYTES=16 EIGEN_MALLOC_ALREADY_ALIGNED=1)
endif()
gtest_discover_tests(orca_private_tests DISCOVERY_TIMEOUT 60)
