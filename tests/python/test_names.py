"""The names the bindings give: the submodules, every class, the enums' values (those of C++)."""

import orca
from orca.constraint import (
    DynamicsEquationConstraint,
    GenericConstraint,
    JointAccelerationLimitConstraint,
    JointTorqueLimitConstraint,
)
from orca.optim import ControlVariable as CV
from orca.task import CartesianTask, GenericTask, JointAccelerationTask, RegularisationTask

from panda_helpers import panda


def test_both_import_spellings_reach_the_same_classes():
    import orca.task
    from orca.optim import Controller

    assert orca.task.CartesianTask is CartesianTask is orca._orca.task.CartesianTask
    assert Controller is orca.optim.Controller
    for name in ["math", "robot", "optim", "task", "constraint", "common"]:
        assert getattr(orca, name).__doc__


def test_every_bound_class_constructs():
    robot = panda()
    objects = [
        orca.math.WeightedEuclidianNormFunction(),
        orca.math.ConstraintFunction(),
        orca.robot.RobotModel(),
        orca.optim.ControlVariableMapping(),
        orca.optim.ControlVariableMapping(7, True),
        orca.optim.Segment(3, 4),
        orca.optim.Problem(),
        orca.optim.QPSolver.create(orca.optim.QPSolverImplType.proxqp),
        orca.optim.Controller("c", robot),
        orca.common.PIDController(3),
        orca.common.CartesianAccelerationPID("servo"),
        CartesianTask("cartesian"),
        JointAccelerationTask("posture"),
        RegularisationTask("regularisation"),
        GenericTask("generic", CV.X),
        DynamicsEquationConstraint(),
        JointTorqueLimitConstraint("torque"),
        JointAccelerationLimitConstraint("acceleration"),
        GenericConstraint("generic", CV.JointTorque),
        orca.task.WrenchTask("wrench"),
        orca.task.AngularMomentumTask("momentum"),
        orca.constraint.JointPositionLimitConstraint("position"),
        orca.constraint.JointVelocityLimitConstraint("velocity"),
        orca.constraint.ContactExistenceConditionConstraint("existence"),
        orca.constraint.LinearizedCoulombConstraint("friction"),
        orca.constraint.PointContact("point"),
    ]
    for o in objects:
        assert o is not None
    assert orca.optim.Segment(3, 4) == orca.optim.Segment(3, 4)
    assert DynamicsEquationConstraint().getName() == "DynamicsEquation"
    assert CartesianTask("cartesian").getControlVariable() == CV.GeneralisedAcceleration


def test_enums_have_the_cpp_value_names():
    expected = {
        orca.optim.ControlVariable: [
            "X", "GeneralisedAcceleration", "FloatingBaseAcceleration", "JointAcceleration", "GeneralisedTorque",
            "FloatingBaseWrench", "JointTorque", "ExternalWrench", "ExternalWrenches", "Composite", "None",
        ],
        orca.robot.BaseType: ["Fixed", "Floating"],
        orca.optim.ReturnCode: [
            "Success", "NotSolvedYet", "PrimalInfeasible", "DualInfeasible", "MaxIterationsReached", "TimeBudgetExceeded",
            "InvalidInput", "NumericalFailure", "TaskFailure",
        ],
        orca.optim.QPSolverImplType: ["proxqp", "eiquadprog", "qpOASES", "daqp"],
        orca.optim.CommandSource: ["NoCommand", "Solution", "HeldCommand", "SafeCommand"],
        orca.optim.ResolutionStrategy: ["OneLevelWeighted", "MultiLevelWeighted", "Generalized"],
        orca.common.TaskState: ["Init", "Activating", "Activated", "Deactivating", "Deactivated", "Error"],
    }
    for enum, names in expected.items():
        assert [e.name for e in enum] == names
    # __str__ is the C++ toString.
    assert str(CV.JointAcceleration) == "JointAcceleration" == orca.optim.toString(CV.JointAcceleration)
    assert str(orca.optim.ReturnCode.PrimalInfeasible) == "PrimalInfeasible"
    assert str(orca.common.TaskState.Activated) == orca.common.toString(orca.common.TaskState.Activated)
