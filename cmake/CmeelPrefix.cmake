# Pinocchio, ProxSuite and their dependencies come as cmeel wheels from PyPI,
# which install a CMake prefix inside the Python environment. Put that prefix
# on CMAKE_PREFIX_PATH unless the caller already chose one.
function(orca_add_cmeel_prefix)
  if(DEFINED ORCA_CMEEL_PREFIX)
    set(prefix ${ORCA_CMEEL_PREFIX})
  else()
    find_package(Python 3.9 REQUIRED COMPONENTS Interpreter)
    execute_process(
      COMMAND ${Python_EXECUTABLE} -m cmeel cmake
      OUTPUT_VARIABLE prefix OUTPUT_STRIP_TRAILING_WHITESPACE
      RESULT_VARIABLE status)
    if(NOT status EQUAL 0)
      message(FATAL_ERROR "'${Python_EXECUTABLE} -m cmeel cmake' failed: install the "
                          "build requirements listed in pyproject.toml (pip install cmeel pin proxsuite eiquadprog cmeel-qpoases)")
    endif()
  endif()
  string(REPLACE ":" ";" prefix "${prefix}")
  list(APPEND CMAKE_PREFIX_PATH ${prefix})
  set(CMAKE_PREFIX_PATH ${CMAKE_PREFIX_PATH} PARENT_SCOPE)
  list(GET prefix 0 first)
  set(ORCA_CMEEL_PREFIX_USED ${first} PARENT_SCOPE)
  message(STATUS "orca: dependencies from ${prefix}")
endfunction()
