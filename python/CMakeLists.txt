find_package(Python 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
execute_process(
  COMMAND ${Python_EXECUTABLE} -m nanobind --cmake_dir
  OUTPUT_VARIABLE nanobind_ROOT OUTPUT_STRIP_TRAILING_WHITESPACE)
find_package(nanobind CONFIG REQUIRED)

# One binding file per C++ namespace; module.cc creates the submodules.
nanobind_add_module(_orca NB_STATIC
  src/module.cc
  src/bind_math.cc
  src/bind_robot.cc
  src/bind_optim.cc
  src/bind_common.cc
  src/bind_task.cc
  src/bind_constraint.cc
  src/bind_configuration.cc
  src/bind_trajectory.cc
  src/bind_locomotion.cc
  src/bind_runtime.cc)
target_link_libraries(_orca PRIVATE orca)
target_compile_options(_orca PRIVATE -Wall -Wextra)
# Every binding file starts with nanobind, Eigen and orca's public headers:
# parsed once for the nine of them.
target_precompile_headers(_orca PRIVATE src/bindings.h)
# _orca lives in site-packages/orca, liborca in site-packages/orca/lib.
set_target_properties(_orca PROPERTIES INSTALL_RPATH "$ORIGIN/lib;$ORIGIN/../cmeel.prefix/lib")
install(TARGETS _orca LIBRARY DESTINATION .)
