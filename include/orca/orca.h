#pragma once

// Everything ORCA offers, in one include.

#include <orca/common/CartesianAccelerationPID.h>
#include <orca/common/ConfigurationNode.h>
#include <orca/common/ControllerConfiguration.h>
#include <orca/common/Error.h>
#include <orca/common/Factory.h>
#include <orca/common/PIDController.h>
#include <orca/common/TaskBase.h>
#include <orca/common/TaskState.h>
#include <orca/constraint/DynamicsEquationConstraint.h>
#include <orca/constraint/GenericConstraint.h>
#include <orca/constraint/JointAccelerationLimitConstraint.h>
#include <orca/constraint/JointBoundConstraint.h>
#include <orca/constraint/JointTorqueLimitConstraint.h>
#include <orca/math/ConstraintFunction.h>
#include <orca/math/SE3Error.h>
#include <orca/math/Types.h>
#include <orca/math/WeightedEuclidianNormFunction.h>
#include <orca/optim/ControlVariable.h>
#include <orca/optim/ControlVariableMapping.h>
#include <orca/optim/Controller.h>
#include <orca/optim/Problem.h>
#include <orca/optim/QPSolver.h>
#include <orca/optim/QPSolverImplType.h>
#include <orca/optim/ResolutionStrategy.h>
#include <orca/optim/ReturnCode.h>
#include <orca/robot/BaseType.h>
#include <orca/robot/PackagePaths.h>
#include <orca/robot/RobotModel.h>
#include <orca/task/CartesianTask.h>
#include <orca/task/GenericTask.h>
#include <orca/task/JointAccelerationTask.h>
#include <orca/task/RegularisationTask.h>
#include <orca/trajectory/MinJerkPoseTrajectory.h>
#include <orca/trajectory/MinJerkTrajectory.h>
