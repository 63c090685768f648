cmake_minimum_required(VERSION 3.22)
project(orca VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release)
endif()

if(SKBUILD)
  set(orca_python_default ON)
else()
  set(orca_python_default OFF)
endif()
option(ORCA_BUILD_PYTHON "Build the nanobind Python extension" ${orca_python_default})
option(ORCA_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

# ccache caches the units that use precompiled headers once told that their
# macros and timestamps are the compiler's to check.
find_program(ORCA_CCACHE ccache)
if(ORCA_CCACHE)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CMAKE_COMMAND} -E env CCACHE_SLOPPINESS=pch_defines,time_macros ${ORCA_CCACHE})
endif()

include(cmake/CmeelPrefix.cmake)
orca_add_cmeel_prefix()

find_package(Eigen3 REQUIRED)
# Boost comes with Pinocchio's wheel, newer than this CMake's FindBoost knows.
set(Boost_NO_WARN_NEW_VERSIONS ON)
find_package(pinocchio REQUIRED)
find_package(proxsuite REQUIRED COMPONENTS proxsuite)
find_package(eiquadprog REQUIRED)
find_package(qpOASES REQUIRED)
find_package(yaml-cpp REQUIRED)
include(cmake/Daqp.cmake)
# qpOASES' package config sets variables only: wrap them in a target like the
# other dependencies (its headers then come in as system headers).
if(NOT TARGET qpOASES::qpOASES)
  add_library(qpOASES::qpOASES SHARED IMPORTED)
  set_target_properties(qpOASES::qpOASES PROPERTIES
    IMPORTED_LOCATION "${qpOASES_LIBRARY}"
    INTERFACE_INCLUDE_DIRECTORIES "${qpOASES_INCLUDE_DIR}")
endif()

set(ORCA_SOURCES
  src/collision/CollisionBody.cc
  src/collision/CollisionScene.cc
  src/collision/ConvexShapes.cc
  src/collision/PairDistance.cc
  src/collision/RobotGeometry.cc
  src/configuration/CollisionLoaders.cc
  src/configuration/ConfigurationNode.cc
  src/configuration/ConstraintLoaders.cc
  src/configuration/ControllerConfiguration.cc
  src/configuration/Factory.cc
  src/configuration/ServoLoaders.cc
  src/configuration/TaskLoaders.cc
  src/constraint/CollisionAvoidanceConstraint.cc
  src/constraint/Contact.cc
  src/constraint/ContactExistenceConditionConstraint.cc
  src/constraint/DynamicsEquationConstraint.cc
  src/constraint/FloatingBaseNotActuatedConstraint.cc
  src/constraint/FrictionContact.cc
  src/constraint/GenericConstraint.cc
  src/constraint/JointAccelerationLimitConstraint.cc
  src/constraint/JointBoundConstraint.cc
  src/constraint/JointPositionLimitConstraint.cc
  src/constraint/JointTorqueLimitConstraint.cc
  src/constraint/JointTorqueRateConstraint.cc
  src/constraint/JointVelocityLimitConstraint.cc
  src/constraint/LinearizedCoulombConstraint.cc
  src/constraint/ObstacleAvoidanceConstraint.cc
  src/constraint/PointContact.cc
  src/constraint/SelfCollisionConstraint.cc
  src/constraint/ViableJointLimitConstraint.cc
  src/controller/Controller.cc
  src/controller/DriveCommand.cc
  src/controller/ObjectRegistry.cc
  src/controller/PairwisePriorities.cc
  src/controller/TorqueOutput.cc
  src/formulation/ControlVariable.cc
  src/formulation/ControlVariableMapping.cc
  src/formulation/Formulation.cc
  src/locomotion/DcmComPattern.cc
  src/locomotion/FootstepPlan.cc
  src/locomotion/SwingTrajectory.cc
  src/locomotion/WalkSchedule.cc
  src/locomotion/WalkingController.cc
  src/math/ConstraintFunction.cc
  src/math/SE3Error.cc
  src/math/WeightedEuclidianNormFunction.cc
  src/optim/ActiveSetGuess.cc
  src/optim/ContradictoryEqualities.cc
  src/optim/DaqpSolver.cc
  src/optim/EiquadprogSolver.cc
  src/optim/EqualityPartition.cc
  src/optim/HeldLevels.cc
  src/optim/LowerLevelElimination.cc
  src/optim/Problem.cc
  src/optim/ProxQPSolver.cc
  src/optim/QPAssembler.cc
  src/optim/QPOASESSolver.cc
  src/optim/QPSolver.cc
  src/optim/QPSolverImplType.cc
  src/optim/ReturnCode.cc
  src/robot/MimicReduction.cc
  src/robot/PackagePaths.cc
  src/robot/PinocchioDynamics.cc
  src/robot/RobotModel.cc
  src/robot/UrdfTree.cc
  src/robot/WorldFrameDynamics.cc
  src/runtime/CycleRecorder.cc
  src/runtime/RealTimeLoop.cc
  src/runtime/SimulatedRobot.cc
  src/servo/CartesianAccelerationPID.cc
  src/servo/PIDController.cc
  src/strategy/Generalized.cc
  src/strategy/GeneralizedProjectors.cc
  src/strategy/MultiLevelWeighted.cc
  src/strategy/OneLevelWeighted.cc
  src/strategy/ResolutionStrategy.cc
  src/strategy/Strategy.cc
  src/task/AngularMomentumTask.cc
  src/task/CartesianTask.cc
  src/task/CoMTask.cc
  src/task/GenericTask.cc
  src/task/JointAccelerationTask.cc
  src/task/JointTorqueTask.cc
  src/task/RegularisationTask.cc
  src/task/TaskBase.cc
  src/task/TaskState.cc
  src/task/WrenchTask.cc
  src/trajectory/MinJerkPoseTrajectory.cc
  src/trajectory/MinJerkTrajectory.cc
)

# The dense arithmetic of the control loop (the reduction of the QP, its
# eliminations, the solvers' interfaces, the rigid-body algorithms) with AVX2
# and FMA when the machine building the library has them: a fifth fewer
# instructions per Talos cycle. (The tasks' small fixed-size algebra gains
# nothing, and GCC 12 then warns on Eigen's unreachable 4-wide paths.)
# Eigen keeps the 16-byte alignment and the plain malloc of the SSE2 code it
# shares objects with (Pinocchio's libraries, the Python module, a user's
# program): left to itself it would align its heap blocks for AVX by its own
# scheme, which code built without AVX cannot free. Its products' and
# triangular solves' scratch blocks are still stored with 32-byte aligned
# AVX stores: taken from malloc (16-byte aligned) they fault, and Eigen 3.4.1
# takes them from the heap above its 128 KiB stack limit (Talos's 152
# variables need 185 KiB). On the stack Eigen aligns them itself, so the limit
# is raised to 4 MiB for these sources (the blocks are bounded by the caches'
# sizes, a few hundred KiB for these problems).
# -DORCA_NATIVE_ARITHMETIC=OFF builds a library for any x86-64.
include(CheckCXXSourceRuns)
set(CMAKE_REQUIRED_FLAGS "-mavx2 -mfma")
check_cxx_source_runs([[
int main() { __builtin_cpu_init(); return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma") ? 0 : 1; }
]] ORCA_MACHINE_HAS_AVX2_FMA)
unset(CMAKE_REQUIRED_FLAGS)
option(ORCA_NATIVE_ARITHMETIC "Build the library with AVX2 and FMA (the building machine has them)"
       ${ORCA_MACHINE_HAS_AVX2_FMA})
set(orca_dense_sources ${ORCA_SOURCES})
list(FILTER orca_dense_sources INCLUDE REGEX "^src/optim/|^src/strategy/|^src/controller/|^src/robot/MimicReduction.cc$|^src/robot/PinocchioDynamics.cc$|^src/robot/RobotModel.cc$|^src/robot/WorldFrameDynamics.cc$")
set(orca_portable_sources ${ORCA_SOURCES})
list(REMOVE_ITEM orca_portable_sources ${orca_dense_sources})

# Eigen and the standard library are parsed once per set of compile flags
# instead of once per translation unit: 1.1 s of the 1.5 s a constraint's
# file takes. Only third-party headers, which do not change while orca is edited.
set(ORCA_PRECOMPILED_HEADERS
  <Eigen/Dense> <algorithm> <cmath> <functional> <limits> <map> <memory> <string> <vector>)

# The compile settings every translation unit of the library shares, whether
# it is built into the library directly or into its dense object library.
function(orca_library_settings target)
  target_include_directories(${target} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:include>)
  target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
  target_compile_features(${target} PUBLIC cxx_std_17)
  target_compile_options(${target} PRIVATE -Wall -Wextra)
  # The public surface is Eigen and the standard library; Pinocchio and the QP
  # solvers are private so that a user's build never sees their headers.
  target_link_libraries(${target}
    PUBLIC Eigen3::Eigen
    PRIVATE pinocchio::pinocchio_default pinocchio::pinocchio_parsers pinocchio::pinocchio_collision eiquadprog::eiquadprog proxsuite::proxsuite
            qpOASES::qpOASES orca_daqp yaml-cpp::yaml-cpp ${CMAKE_DL_LIBS})
  target_precompile_headers(${target} PRIVATE ${ORCA_PRECOMPILED_HEADERS})
  if(ORCA_SANITIZE)
    # Under ASan, Eigen stops trusting malloc's alignment and frees with its own
    # scheme, which would not match the objects allocated inside the
    # (uninstrumented) Pinocchio libraries.
    target_compile_definitions(${target} PUBLIC EIGEN_MALLOC_ALREADY_ALIGNED=1)
    target_compile_options(${target} PUBLIC -fsanitize=address,undefined -fno-omit-frame-pointer)
    target_link_options(${target} PUBLIC -fsanitize=address,undefined)
  endif()
  # Outside a wheel, the robot descriptions are found in the dependencies'
  # prefix the library was built against.
  if(NOT SKBUILD)
    target_compile_definitions(${target} PRIVATE ORCA_DEPENDENCIES_SHARE_DIR="${ORCA_CMEEL_PREFIX_USED}/share")
  endif()
endfunction()

if(ORCA_NATIVE_ARITHMETIC)
  add_library(orca_dense OBJECT ${orca_dense_sources})
  set_target_properties(orca_dense PROPERTIES POSITION_INDEPENDENT_CODE ON)
  orca_library_settings(orca_dense)
  target_compile_options(orca_dense PRIVATE -mavx2 -mfma)
  target_compile_definitions(orca_dense PRIVATE EIGEN_MAX_ALIGN_BYTES=16 EIGEN_MALLOC_ALREADY_ALIGNED=1
                                                EIGEN_STACK_ALLOCATION_LIMIT=4194304)
  add_library(orca SHARED ${orca_portable_sources} $<TARGET_OBJECTS:orca_dense>)
else()
  add_library(orca SHARED ${ORCA_SOURCES})
endif()
add_library(orca::orca ALIAS orca)
orca_library_settings(orca)
# The cycle recorder's writer thread.
find_package(Threads REQUIRED)
target_link_libraries(orca PRIVATE Threads::Threads)
set_target_properties(orca PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})

# Inside a wheel the library lands in site-packages/orca/lib, next to
# site-packages/cmeel.prefix/lib where Pinocchio lives.
if(SKBUILD)
  set_target_properties(orca PROPERTIES INSTALL_RPATH "$ORIGIN/../../cmeel.prefix/lib")
else()
  set_target_properties(orca PROPERTIES INSTALL_RPATH_USE_LINK_PATH TRUE)
endif()

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
set(ORCA_CMAKE_DIR lib/cmake/orca)
install(TARGETS orca EXPORT orcaTargets
  LIBRARY DESTINATION lib ARCHIVE DESTINATION lib RUNTIME DESTINATION bin
  INCLUDES DESTINATION include)
install(DIRECTORY include/ DESTINATION include)
install(EXPORT orcaTargets NAMESPACE orca:: DESTINATION ${ORCA_CMAKE_DIR})
configure_package_config_file(cmake/orcaConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/orcaConfig.cmake INSTALL_DESTINATION ${ORCA_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/orcaConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/orcaConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/orcaConfigVersion.cmake DESTINATION ${ORCA_CMAKE_DIR})

if(ORCA_BUILD_PYTHON)
  add_subdirectory(python)
endif()
