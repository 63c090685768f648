"""The Python bindings of the whole C++ API, checked against independent values
(Pinocchio's own Python bindings, hand-computed layouts, the C++ tasks)."""

import gc
import weakref
from pathlib import Path

import numpy as np
import pinocchio
import pytest

import orca
from orca.constraint import (
    DynamicsEquationConstraint,
    GenericConstraint,
    JointAccelerationLimitConstraint,
    JointTorqueLimitConstraint,
)
from orca.optim import ControlVariable as CV
from orca.task import CartesianTask, GenericTask, JointAccelerationTask, RegularisationTask

PANDA = "package://example-robot-data/robots/panda_description/urdf/panda.urdf"
HAND = "panda_hand"
# The start posture of examples/cpp/PandaReachScenario.h.
Q0 = np.array([0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785, 0.02, 0.02])
NDOF = 9
KP, KD = 25.0, 10.0


@pytest.fixture(scope="module")
def reference():
    """The same Panda loaded by Pinocchio's own Python bindings."""
    import cmeel

    robots = Path(cmeel.__file__).resolve().parent.parent / "cmeel.prefix/share/example-robot-data/robots"
    model = pinocchio.buildModelFromUrdf(str(robots / "panda_description/urdf/panda.urdf"))
    return model, model.createData()


def panda(q=Q0, v=None):
    robot = orca.robot.RobotModel("panda")
    robot.loadModelFromFile(PANDA)
    robot.setRobotState(q, np.zeros(NDOF) if v is None else v)
    return robot


def random_state(seed):
    rng = np.random.default_rng(seed)
    robot = panda()
    q = rng.uniform(robot.getJointPosMin(), robot.getJointPosMax())
    v = rng.uniform(-1.0, 1.0, NDOF)
    return q, v


def reach_task(robot):
    """The hand sent to a pose 5 cm away, so that the reach actually moves the arm."""
    servo = orca.common.CartesianAccelerationPID("hand_servo")
    servo.setControlFrame(HAND)
    servo.pid().setProportionalGain(100.0)
    servo.pid().setDerivativeGain(20.0)
    target = robot.getTransform(HAND)
    target[:3, 3] += [0.05, -0.03, 0.04]
    servo.setDesiredPose(target)
    reach = CartesianTask("reach")
    reach.setServoController(servo)
    return reach


def reach_controller(robot, posture, solver=orca.optim.QPSolverImplType.proxqp):
    """PandaReachScenario's controller, with the given posture task."""
    controller = orca.optim.Controller("controller", robot, orca.optim.ResolutionStrategy.OneLevelWeighted, solver)
    controller.addTask(reach_task(robot))

    posture.setWeight(1e-4)
    controller.addTask(posture)

    controller.addConstraint(JointTorqueLimitConstraint("torque_limits"))
    acc = JointAccelerationLimitConstraint("acceleration_limits")
    acc.setLimits(np.full(NDOF, -20.0), np.full(NDOF, 20.0))
    controller.addConstraint(acc)
    controller.activateTasksAndConstraints()
    return controller


def cpp_posture(q_des=Q0):
    task = JointAccelerationTask("posture")
    task.pid().setProportionalGain(KP)
    task.pid().setDerivativeGain(KD)
    task.setDesired(q_des, np.zeros(NDOF), np.zeros(NDOF))
    return task


class PythonPosture(GenericTask):
    """JointAccelerationTask written in Python: E = I, f = -(qdd_des + Kp (q_des - q) + Kd (qd_des - qd))."""

    def __init__(self, name, q_des, kp, kd):
        super().__init__(name, CV.JointAcceleration)
        self.q_des = np.array(q_des)
        self.kp, self.kd = kp, kd
        self.updates = 0
        self.activations = 0

    def onActivation(self):
        super().onActivation()  # reaches the C++ base, not this override again
        self.activations += 1

    def onResize(self):
        n = self.getVariableSize()
        self.euclidianNorm().resize(n, n)
        self.euclidianNorm().setE(np.eye(n))

    def onUpdateAffineFunction(self, current_time, dt):
        robot = self.robot()
        desired = self.kp * (self.q_des - robot.getJointPos()) + self.kd * (np.zeros(NDOF) - robot.getJointVel())
        self.euclidianNorm().f()[:] = -desired
        self.updates += 1


# --- construction and names ------------------------------------------------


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
        orca.optim.QPSolverImplType: ["proxqp", "eiquadprog", "qpOASES"],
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


def test_regularisation_task_builds_each_instantiation():
    for variable in [CV.X, CV.JointAcceleration, CV.JointTorque, CV.GeneralisedTorque, CV.ExternalWrenches]:
        task = RegularisationTask("r", variable)
        assert isinstance(task, GenericTask)
        assert task.getControlVariable() == variable
        assert type(task).__name__ == "_RegularisationTask_" + variable.name
    assert RegularisationTask("r").getControlVariable() == CV.X
    with pytest.raises(RuntimeError, match="no regularisation on Composite; expected one of X, "):
        RegularisationTask("r", CV.Composite)


# --- free functions ----------------------------------------------------------


def test_math_free_functions_match_pinocchio():
    rng = np.random.default_rng(1)
    w = rng.uniform(-1.0, 1.0, 3)
    w *= 2.5 / np.linalg.norm(w)
    R = pinocchio.exp3(w)
    np.testing.assert_allclose(orca.math.log3(R), pinocchio.log3(R), atol=1e-12)

    current = pinocchio.SE3(pinocchio.exp3(rng.uniform(-1, 1, 3)), rng.uniform(-1, 1, 3))
    desired = pinocchio.SE3(pinocchio.exp3(rng.uniform(-1, 1, 3)), rng.uniform(-1, 1, 3))
    error = orca.math.poseError(desired.homogeneous, current.homogeneous)
    np.testing.assert_allclose(error[:3], desired.translation - current.translation, atol=1e-12)
    np.testing.assert_allclose(error[3:], pinocchio.log3(desired.rotation @ current.rotation.T), atol=1e-12)


def test_package_uris_resolve():
    path = orca.robot.resolvePackageUri(PANDA)
    assert Path(path).is_file() and path.endswith("panda.urdf")
    assert any(Path(root).is_dir() for root in orca.robot.packageSearchRoots())
    with pytest.raises(RuntimeError, match="no-such-package"):
        orca.robot.resolvePackageUri("package://no-such-package/robot.urdf")


# --- robot model against Pinocchio --------------------------------------------


def test_robot_model_matches_pinocchio(reference):
    model, data = reference
    q, v = random_state(2)
    robot = panda(q, v)

    assert robot.getNrOfDegreesOfFreedom() == model.nv == NDOF
    assert robot.getJointNames() == list(model.names[1:])
    np.testing.assert_array_equal(robot.getJointPos(), q)
    np.testing.assert_array_equal(robot.getJointVel(), v)
    np.testing.assert_allclose(robot.getJointPosMin(), model.lowerPositionLimit)
    np.testing.assert_allclose(robot.getJointPosMax(), model.upperPositionLimit)
    np.testing.assert_allclose(robot.getJointVelMax(), model.velocityLimit)
    np.testing.assert_allclose(robot.getJointTorqueMax(), model.effortLimit)
    assert robot.getTotalMass() == pytest.approx(pinocchio.computeTotalMass(model))

    M = pinocchio.crba(model, data, q)
    M = np.triu(M) + np.triu(M, 1).T
    np.testing.assert_allclose(robot.getMassMatrix(), M, atol=1e-10)
    nle = pinocchio.nonLinearEffects(model, data, q, v)
    np.testing.assert_allclose(robot.getGeneralizedBiasForces(), nle, atol=1e-9)
    gravity = pinocchio.computeGeneralizedGravity(model, data, q)
    np.testing.assert_allclose(robot.getGeneralizedGravityTorques(), gravity, atol=1e-9)
    np.testing.assert_allclose(robot.getCenterOfMassPosition(), pinocchio.centerOfMass(model, data, q), atol=1e-12)

    pinocchio.forwardKinematics(model, data, q, v, np.zeros(NDOF))
    pinocchio.computeJointJacobians(model, data, q)
    pinocchio.updateFramePlacements(model, data)
    frame = model.getFrameId(HAND)
    index = robot.getFrameIndex(HAND)
    assert robot.getFrameNames()[index] == HAND
    world = pinocchio.ReferenceFrame.LOCAL_WORLD_ALIGNED
    J = pinocchio.getFrameJacobian(model, data, frame, world)
    bias = pinocchio.getFrameClassicalAcceleration(model, data, frame, world).vector
    velocity = pinocchio.getFrameVelocity(model, data, frame, world).vector
    # Frame queries by name and by index are both reachable and agree.
    for key in (HAND, index):
        np.testing.assert_allclose(robot.getTransform(key), data.oMf[frame].homogeneous, atol=1e-12)
        np.testing.assert_allclose(robot.getFrameFreeFloatingJacobian(key), J, atol=1e-12)
        np.testing.assert_allclose(robot.getFrameBiasAcc(key), bias, atol=1e-10)
        np.testing.assert_allclose(robot.getFrameVelocity(key), velocity, atol=1e-12)


def test_robot_getters_are_copies_not_views():
    robot = panda()
    M = robot.getMassMatrix()
    M[:] = 0.0
    assert np.all(np.diag(robot.getMassMatrix()) > 0.0)
    q_before = robot.getJointPos()
    robot.setRobotState(Q0 + 0.1, np.zeros(NDOF))
    np.testing.assert_array_equal(q_before, Q0)


# --- optimisation vector layout -------------------------------------------------


def test_control_variable_mapping_layout():
    fixed = orca.optim.ControlVariableMapping(9, False)
    assert fixed.getTotalSize() == 18
    assert (fixed.getIndex(CV.JointAcceleration), fixed.getSize(CV.JointAcceleration)) == (0, 9)
    assert (fixed.getIndex(CV.JointTorque), fixed.getSize(CV.JointTorque)) == (9, 9)
    assert fixed.getSize(CV.FloatingBaseAcceleration) == 0

    # Floating base, 7 joints, two contacts: [dnu_fb 6 ; dnu_j 7 ; tau_fb 6 ; tau_j 7 ; w_0 6 ; w_1 6].
    mapping = orca.optim.ControlVariableMapping(7, True)
    assert mapping.addExternalWrench("left_foot") == 0
    assert mapping.addExternalWrench("right_foot") == 1
    assert mapping.getExternalWrenchFrames() == ["left_foot", "right_foot"]
    assert mapping.isFloatingBase() and mapping.getNumberOfExternalWrenches() == 2
    assert mapping.getTotalSize() == 38
    expected = {
        CV.X: (0, 38),
        CV.GeneralisedAcceleration: (0, 13),
        CV.FloatingBaseAcceleration: (0, 6),
        CV.JointAcceleration: (6, 7),
        CV.GeneralisedTorque: (13, 13),
        CV.FloatingBaseWrench: (13, 6),
        CV.JointTorque: (19, 7),
        CV.ExternalWrenches: (26, 12),
        CV["None"]: (0, 0),
    }
    for variable, (start, size) in expected.items():
        assert mapping.getSegment(variable) == orca.optim.Segment(start, size), variable
    assert mapping.getSegment(CV.ExternalWrench, 1) == orca.optim.Segment(32, 6)
    with pytest.raises(RuntimeError, match="ExternalWrench index 2 out of range"):
        mapping.getSegment(CV.ExternalWrench, 2)
    mapping.removeExternalWrench(0)
    assert mapping.getExternalWrenchFrames() == ["right_foot"] and mapping.getTotalSize() == 32


def test_controller_layout_and_default_objects():
    robot = panda()
    controller = orca.optim.Controller("c", robot)
    assert controller.getRobotModel() is robot
    assert controller.getControlVariableMapping().getTotalSize() == 2 * NDOF
    assert [t.getName() for t in controller.getTasks()] == ["GlobalRegularisation"]
    assert [c.getName() for c in controller.getConstraints()] == ["DynamicsEquation"]
    assert isinstance(controller.getTask("GlobalRegularisation"), GenericTask)
    assert isinstance(controller.getConstraint("DynamicsEquation"), DynamicsEquationConstraint)
    assert controller.getReturnCode() == orca.optim.ReturnCode.NotSolvedYet
    assert not controller.solutionFound()


# --- the controller on the Panda ---------------------------------------------------


def test_panda_controller_torque_is_inverse_dynamics_of_its_acceleration(reference):
    model, data = reference
    q, v = Q0.copy(), np.linspace(-0.3, 0.3, NDOF)
    robot = panda(q, v)
    controller = reach_controller(robot, cpp_posture())
    assert controller.tasksAndConstraintsDeactivated() is False
    for step in range(3):
        assert controller.update(step * 1e-3, 1e-3)
        assert controller.solutionFound()
        assert controller.getReturnCode() == orca.optim.ReturnCode.Success

    x = controller.getSolution()
    assert x.shape == (2 * NDOF,) and np.all(np.isfinite(x))
    qdd = controller.getJointAccelerationCommand()
    tau = controller.getJointTorqueCommand()
    np.testing.assert_array_equal(x[:NDOF], qdd)
    np.testing.assert_array_equal(x[NDOF:], tau)
    assert np.linalg.norm(qdd) > 1e-3  # the reach moves the arm
    expected = pinocchio.rnea(model, data, q, v, qdd)
    np.testing.assert_allclose(tau, expected, rtol=1e-6, atol=1e-6 * np.linalg.norm(expected))

    # The limits hold, and the QP the controller assembled is reachable.
    assert np.all(np.abs(tau) <= robot.getJointTorqueMax() + 1e-9)
    assert np.all(np.abs(qdd) <= 20.0 + 1e-9)
    problem = controller.getProblem()
    assert problem.getNumberOfVariables() == 2 * NDOF
    assert problem.getHessian().shape == (2 * NDOF, 2 * NDOF)
    assert controller.getSolver().getImplType() == orca.optim.QPSolverImplType.proxqp

    controller.removeGravityTorquesFromSolution(True)
    assert controller.update(3e-3, 1e-3)
    np.testing.assert_allclose(controller.getJointTorqueCommand() + robot.getGeneralizedGravityTorques(),
                               controller.getSolution()[NDOF:], atol=1e-12)


@pytest.mark.parametrize("solver", list(orca.optim.QPSolverImplType))
def test_every_solver_gives_the_same_torque(solver):
    robot = panda(Q0, np.linspace(-0.3, 0.3, NDOF))
    reference_tau = reach_controller(panda(Q0, np.linspace(-0.3, 0.3, NDOF)), cpp_posture())
    assert reference_tau.update(0.0, 1e-3)
    controller = reach_controller(robot, cpp_posture(), solver)
    assert controller.update(0.0, 1e-3), controller.getReturnCode()
    np.testing.assert_allclose(controller.getJointTorqueCommand(), reference_tau.getJointTorqueCommand(),
                               rtol=1e-5, atol=1e-6)


def test_solver_budgets_are_set_through_the_controller():
    controller = reach_controller(panda(Q0, np.zeros(NDOF)), cpp_posture())
    solver = controller.getSolver()
    assert solver.getIterationBudget() == 1000 and solver.getTimeBudget() == 0.0
    solver.setTimeBudget(1e-9)  # no solve is that fast: the result is refused
    assert not controller.update(0.0, 1e-3)
    assert controller.getReturnCode() == orca.optim.ReturnCode.TimeBudgetExceeded
    assert np.isfinite(controller.getJointTorqueCommand()).all()
    assert controller.getSolver().getSolveTime() > 1e-9
    solver.setTimeBudget(0.0)
    assert controller.update(1e-3, 1e-3)
    with pytest.raises(RuntimeError, match="iteration budget 0: expected a positive number"):
        solver.setIterationBudget(0)


def test_fallback_policy_and_rate_limit_from_python():
    controller = reach_controller(panda(Q0, np.zeros(NDOF)), cpp_posture())
    controller.setFallbackPolicy(orca.optim.FallbackPolicy(hold_cycles=0, joint_damping=0.0))
    assert controller.getFallbackPolicy().hold_cycles == 0
    assert controller.getCommandSource() == orca.optim.CommandSource.NoCommand
    assert controller.update(0.0, 1e-3)
    assert controller.getCommandSource() == orca.optim.CommandSource.Solution
    rate = np.full(NDOF, 100.0)
    controller.setTorqueRateLimit(rate)
    np.testing.assert_array_equal(controller.getTorqueRateLimit(), rate)
    controller.getSolver().setTimeBudget(1e-9)  # every solve now fails: the safe command at once
    assert not controller.update(1e-3, 1e-3)
    assert controller.getCommandSource() == orca.optim.CommandSource.SafeCommand
    with pytest.raises(RuntimeError, match="expected a finite value >= 0"):
        controller.setFallbackPolicy(orca.optim.FallbackPolicy(hold_cycles=1, joint_damping=-1.0))
    with pytest.raises(RuntimeError, match="expected 9 values"):
        controller.setTorqueRateLimit(np.ones(3))


def test_a_soft_constraint_from_python_keeps_the_problem_feasible():
    # Torques too weak to hold the arm, accelerations too limited to let it fall.
    robot = panda(Q0, np.zeros(NDOF))
    controller = reach_controller(robot, cpp_posture(), orca.optim.QPSolverImplType.eiquadprog)
    controller.removeConstraint("acceleration_limits")  # hard, it would let the arm fall no faster than 20 rad/s^2
    torque = JointTorqueLimitConstraint("weak_torques")
    torque.setLimits(np.full(NDOF, -1e-3), np.full(NDOF, 1e-3))
    acceleration = JointAccelerationLimitConstraint("slow")
    acceleration.setLimits(np.full(NDOF, -1e-2), np.full(NDOF, 1e-2))
    for constraint in (torque, acceleration):
        controller.addConstraint(constraint)
        constraint.activate()
    assert not controller.update(0.0, 1e-3)
    assert controller.getReturnCode() == orca.optim.ReturnCode.PrimalInfeasible

    acceleration.makeSoft(1e4)
    assert acceleration.isSoft() and acceleration.getSoftWeight() == 1e4
    assert controller.update(1e-3, 1e-3), controller.getReturnCode()
    assert controller.getSolvedProblem().getNumberOfSlackVariables() == NDOF
    a = controller.getJointAccelerationCommand()
    outside = np.where(a > 1e-2, a - 1e-2, np.where(a < -1e-2, a + 1e-2, 0.0))
    np.testing.assert_allclose(acceleration.getViolation(), outside, atol=1e-9)
    assert np.abs(outside).max() > 1.0  # gravity wins
    x = controller.getSolution()
    tau = x[controller.getControlVariableMapping().getIndex(CV.JointTorque) :][:NDOF]
    assert np.abs(tau).max() <= 1e-3 + 1e-7
    with pytest.raises(RuntimeError, match="expected a finite weight > 0"):
        acceleration.makeSoft(-1.0)
    acceleration.makeHard()
    assert not controller.update(2e-3, 1e-3)


def test_priority_levels_from_python():
    # The hand at level 0, a posture far away at level 1: strictly, the hand
    # gets its acceleration; weighted together, it gives way.
    residuals = {}
    for strategy in (orca.optim.ResolutionStrategy.OneLevelWeighted, orca.optim.ResolutionStrategy.MultiLevelWeighted):
        robot = panda(Q0, np.zeros(NDOF))
        controller = orca.optim.Controller("c", robot, strategy, orca.optim.QPSolverImplType.eiquadprog)
        reach = reach_task(robot)
        reach.setPriorityLevel(0)
        controller.addTask(reach)
        posture = cpp_posture(Q0 + 0.5)
        posture.setPriorityLevel(1)
        controller.addTask(posture)
        controller.activateTasksAndConstraints()
        assert controller.update(0.0, 1e-3), controller.getReturnCode()
        levels = 2 if strategy == orca.optim.ResolutionStrategy.MultiLevelWeighted else 1
        assert controller.getNumberOfSolvedLevels() == levels
        x = controller.getSolution()
        residuals[strategy] = np.linalg.norm(reach.getE() @ x[:NDOF] + reach.getf())
    assert residuals[orca.optim.ResolutionStrategy.MultiLevelWeighted] < 1e-5
    assert residuals[orca.optim.ResolutionStrategy.OneLevelWeighted] > 1e-2

    # Generalized: the levels give priority 1 (strict); 0 is the weighted sum;
    # an exchange over a duration swaps them.
    robot = panda(Q0, np.zeros(NDOF))
    controller = orca.optim.Controller("c", robot, orca.optim.ResolutionStrategy.Generalized,
                                       orca.optim.QPSolverImplType.eiquadprog)
    reach = reach_task(robot)
    controller.addTask(reach)
    posture = cpp_posture(Q0 + 0.5)
    posture.setPriorityLevel(1)
    controller.addTask(posture)
    controller.activateTasksAndConstraints()
    assert controller.getTaskPriority("reach", posture.getName()) == 1.0
    assert controller.update(0.0, 1e-3)
    x = controller.getSolution()
    assert np.linalg.norm(reach.getE() @ x[:NDOF] + reach.getf()) < 1e-5
    controller.setTaskPriority("reach", posture.getName(), 0.0)
    assert controller.update(0.0, 1e-3)
    x = controller.getSolution()
    weighted = np.linalg.norm(reach.getE() @ x[:NDOF] + reach.getf())
    assert abs(weighted - residuals[orca.optim.ResolutionStrategy.OneLevelWeighted]) < 1e-6
    controller.setTaskPriority("reach", posture.getName(), 1.0)
    controller.exchangeTaskPriorities("reach", posture.getName(), 0.01)
    assert controller.priorityTransitionInProgress()
    for k in range(12):
        controller.update(k * 1e-3, 1e-3)
    assert not controller.priorityTransitionInProgress()
    assert controller.getTaskPriority(posture.getName(), "reach") == 1.0
    with pytest.raises(RuntimeError, match=r"\[0, 1\]"):
        controller.setTaskPriority("reach", posture.getName(), 1.5)


def test_task_lifecycle_and_removal():
    robot = panda()
    controller = reach_controller(robot, cpp_posture())
    reach = controller.getTask("reach")
    assert isinstance(reach, CartesianTask)
    assert reach.getState() == orca.common.TaskState.Activated
    assert reach.servoController().getControlFrame() == HAND
    controller.deactivateTasksAndConstraints()
    assert controller.tasksAndConstraintsDeactivated()
    controller.removeTask("reach")
    controller.removeConstraint("torque_limits")
    assert [t.getName() for t in controller.getTasks()] == ["GlobalRegularisation", "posture"]
    with pytest.raises(RuntimeError, match="no task named 'reach'"):
        controller.getTask("reach")

    task = JointAccelerationTask("ramped")
    task.setRampDuration(0.1)
    controller.addTask(task)
    assert task.activate()
    assert task.getState() == orca.common.TaskState.Activating
    controller.update(0.0, 0.05)
    assert 0.0 < task.getRampFactor() < 1.0
    assert task.getEffectiveWeight() == pytest.approx(task.getRampFactor())
    controller.update(0.05, 0.05)
    assert task.getState() == orca.common.TaskState.Activated


def test_dynamics_equation_constraint_alone_matches_pinocchio(reference):
    model, data = reference
    dynamics = DynamicsEquationConstraint()
    dynamics.loadRobotModel(PANDA)
    dynamics.update()
    q = dynamics.robot().getJointPos()
    C = dynamics.getConstraintMatrix()
    assert C.shape == (NDOF, 2 * NDOF)
    M = pinocchio.crba(model, data, q)
    M = np.triu(M) + np.triu(M, 1).T
    np.testing.assert_allclose(C[:, :NDOF], -M, atol=1e-10)
    np.testing.assert_array_equal(C[:, NDOF:], np.eye(NDOF))
    np.testing.assert_allclose(dynamics.getLowerBound(), pinocchio.rnea(model, data, q, np.zeros(NDOF), np.zeros(NDOF)),
                               atol=1e-9)
    np.testing.assert_array_equal(dynamics.getLowerBound(), dynamics.getUpperBound())

    dynamics.setGravity(np.zeros(3))
    dynamics.update()
    np.testing.assert_allclose(dynamics.getLowerBound(), np.zeros(NDOF), atol=1e-12)


def test_a_task_updates_alone_given_a_robot_and_a_layout():
    q, v = random_state(5)
    robot = panda(q, v)
    task = JointAccelerationTask("posture")
    task.pid().setProportionalGain(KP)
    task.pid().setDerivativeGain(KD)
    task.setRobotModel(robot)
    task.setControlVariableMapping(orca.optim.ControlVariableMapping(NDOF, False))
    task.resize()
    assert task.getSegments() == [orca.optim.Segment(0, NDOF)] and task.getVariableSize() == NDOF
    task.setDesired(Q0, np.zeros(NDOF), np.zeros(NDOF))
    assert task.activate()
    task.update(0.0, 1e-3)
    np.testing.assert_array_equal(task.getE(), np.eye(NDOF))
    np.testing.assert_allclose(task.getf(), -(KP * (Q0 - q) - KD * v), rtol=1e-12)
    assert task.robot() is robot and task.mapping().getTotalSize() == 2 * NDOF


# --- numpy views of the functions ------------------------------------------------


def test_norm_views_write_the_cpp_matrices():
    norm = orca.math.WeightedEuclidianNormFunction()
    norm.resize(2, 3)
    E = np.array([[1.0, 2.0, 0.0], [0.0, 1.0, -1.0]])
    f = np.array([0.5, -2.0])
    norm.E()[:] = E
    norm.f()[:] = f
    np.testing.assert_array_equal(norm.E(), E)
    norm.computeQuadraticCost()
    np.testing.assert_allclose(norm.getHessian(), E.T @ E)
    np.testing.assert_allclose(norm.getGradient(), E.T @ f)
    x = np.array([1.0, 2.0, 3.0])
    assert norm.evaluate(x) == pytest.approx(np.sum((E @ x + f) ** 2))

    norm.setE(2 * E)
    norm.setf(2 * f)
    np.testing.assert_array_equal(norm.E(), 2 * E)
    with pytest.raises(RuntimeError, match=r"setE: E is 2x3, got 3x3"):
        norm.setE(np.eye(3))
    with pytest.raises(RuntimeError, match=r"setf: f is 2x1, got 3x1"):
        norm.setf(np.zeros(3))

    function = orca.math.ConstraintFunction()
    function.resize(1, 2)
    assert np.all(np.isinf(function.lowerBound()))
    function.C()[:] = [[1.0, 1.0]]
    function.setBounds(np.array([-1.0]), np.array([1.0]))
    assert function.violation(np.array([1.0, 1.5])) == pytest.approx(1.5)
    assert function.violation(np.array([0.2, 0.3])) == 0.0


# --- tasks and constraints written in Python ------------------------------------------


def test_python_posture_task_equals_the_cpp_one():
    q, v = random_state(3)
    q_des = Q0
    python_task = PythonPosture("posture", q_des, KP, KD)
    python_controller = reach_controller(panda(q, v), python_task)
    cpp_controller = reach_controller(panda(q, v), cpp_posture(q_des))
    assert python_controller.getTask("posture") is python_task

    for step in range(3):
        assert python_controller.update(step * 1e-3, 1e-3)
        assert cpp_controller.update(step * 1e-3, 1e-3)
    assert python_task.updates == 3 and python_task.activations == 1
    cpp_task = cpp_controller.getTask("posture")
    np.testing.assert_allclose(python_task.getE(), cpp_task.getE(), atol=0)
    np.testing.assert_allclose(python_task.getf(), cpp_task.getf(), rtol=1e-12, atol=1e-12)
    tau_cpp = cpp_controller.getJointTorqueCommand()
    np.testing.assert_allclose(python_controller.getJointTorqueCommand(), tau_cpp,
                               rtol=1e-9, atol=1e-9 * np.linalg.norm(tau_cpp))


def test_python_task_survives_del_while_the_controller_holds_it():
    controller = reach_controller(panda(), PythonPosture("posture", Q0 + 0.1, KP, KD))
    task = controller.getTask("posture")
    alive = weakref.ref(task)
    assert controller.update(0.0, 1e-3)
    del task
    gc.collect()
    assert alive() is not None
    assert controller.update(1e-3, 1e-3)
    assert np.all(np.isfinite(controller.getJointTorqueCommand()))
    assert controller.getTask("posture").updates == 2
    assert type(controller.getTask("posture")) is PythonPosture

    # Once the controller lets go, nothing else keeps it.
    controller.removeTask("posture")
    gc.collect()
    assert alive() is None


def test_a_cycle_through_the_controller_is_collected():
    controller = orca.optim.Controller("c", panda())
    task = PythonPosture("posture", Q0, KP, KD)
    task.controller = controller  # task -> controller -> (C++ shared_ptr) -> task
    controller.addTask(task)
    alive = weakref.ref(task)
    del controller, task
    gc.collect()
    assert alive() is None


class PythonAccelerationBox(GenericConstraint):
    """lb <= dnu_j <= ub, written in Python; as a bound or as general rows C = I."""

    def __init__(self, name, limit, bound):
        super().__init__(name, CV.JointAcceleration)
        self.limit = limit
        self.bound = bound

    def isBound(self):
        return self.bound

    def onResize(self):
        n = self.getVariableSize()
        self.constraintFunction().resize(n, n)
        self.constraintFunction().C()[:] = np.eye(n)

    def onUpdateConstraintFunction(self, current_time, dt):
        self.constraintFunction().lowerBound()[:] = -self.limit
        self.constraintFunction().upperBound()[:] = self.limit


@pytest.mark.parametrize("bound", [True, False])
def test_python_constraint_equals_the_cpp_one(bound):
    q, v = random_state(4)
    limit = 2.0  # tight enough to be active for the reach

    def controller_with(constraint):
        robot = panda(q, v)
        controller = reach_controller(robot, cpp_posture())
        controller.removeConstraint("acceleration_limits")
        controller.addConstraint(constraint)
        constraint.activate()
        assert controller.update(0.0, 1e-3), controller.getReturnCode()
        return controller

    cpp_box = JointAccelerationLimitConstraint("box")
    cpp_box.setLimits(np.full(NDOF, -limit), np.full(NDOF, limit))
    cpp = controller_with(cpp_box)
    python_box = PythonAccelerationBox("box", limit, bound)
    python = controller_with(python_box)

    qdd = python.getJointAccelerationCommand()
    assert np.max(np.abs(qdd)) == pytest.approx(limit, abs=1e-6)  # the box is active
    assert np.all(np.abs(qdd) <= limit + 1e-6)
    np.testing.assert_array_equal(python_box.getConstraintMatrix(), np.eye(NDOF))
    np.testing.assert_array_equal(python_box.getUpperBound(), np.full(NDOF, limit))
    # As a bound it is the very same QP as the C++ constraint; as rows, the same optimum.
    tolerance = 1e-9 if bound else 1e-5
    tau = cpp.getJointTorqueCommand()
    np.testing.assert_allclose(python.getJointTorqueCommand(), tau, rtol=tolerance,
                               atol=tolerance * np.linalg.norm(tau))


# --- errors ------------------------------------------------------------------------


def test_errors_surface_with_their_message():
    robot = panda()
    controller = orca.optim.Controller("c", robot)
    with pytest.raises(RuntimeError, match="must be loaded"):
        orca.optim.Controller("c", orca.robot.RobotModel("empty"))
    with pytest.raises(RuntimeError, match="frame index 100 out of range"):
        robot.getTransform(100)

    # Unknown frame: found when the task is activated.
    servo = orca.common.CartesianAccelerationPID("servo")
    servo.setControlFrame("nope")
    reach = CartesianTask("reach")
    reach.setServoController(servo)
    with pytest.raises(RuntimeError, match="unknown frame 'nope'"):
        controller.addTask(reach)

    # Wrong sizes.
    posture = JointAccelerationTask("posture")
    controller.addTask(posture)
    with pytest.raises(RuntimeError, match="expected 9"):
        posture.setDesired(np.zeros(3), np.zeros(3), np.zeros(3))
    with pytest.raises(RuntimeError, match="already added"):
        controller.addTask(posture)
    limits = JointTorqueLimitConstraint("torque")
    controller.addConstraint(limits)
    with pytest.raises(RuntimeError, match="torque"):
        limits.setLimits(np.zeros(2), np.ones(2))
    with pytest.raises(RuntimeError, match="cannot be removed"):
        controller.removeConstraint("DynamicsEquation")
    with pytest.raises(RuntimeError, match="weight"):
        posture.setWeight(-1.0)


def test_python_task_errors_surface_with_their_message():
    controller = orca.optim.Controller("c", panda())

    class WrongColumns(GenericTask):
        def onResize(self):
            self.euclidianNorm().resize(3, 2)

        def onUpdateAffineFunction(self, current_time, dt):
            pass

    with pytest.raises(RuntimeError, match=r"task 'wrong': after onResize, E is 3x2, expected 9 columns"):
        controller.addTask(WrongColumns("wrong", CV.JointAcceleration))
    assert [t.getName() for t in controller.getTasks()] == ["GlobalRegularisation"]

    class NoUpdate(GenericTask):
        def onResize(self):
            self.euclidianNorm().resize(1, self.getVariableSize())

    # Nothing raises out of update: a task that fails makes it return False.
    task = NoUpdate("no_update", CV.X)
    controller.addTask(task)
    task.activate()
    assert not controller.update(0.0, 1e-3)
    assert controller.getReturnCode() == orca.optim.ReturnCode.TaskFailure
    assert "pure virtual" in controller.getErrorMessage()

    class Failing(GenericTask):
        def onResize(self):
            self.euclidianNorm().resize(1, self.getVariableSize())

        def onUpdateAffineFunction(self, current_time, dt):
            raise ValueError("failing on purpose")

    controller.removeTask("no_update")
    failing = Failing("failing", CV.X)
    controller.addTask(failing)
    failing.activate()
    assert not controller.update(0.0, 1e-3)
    assert controller.getReturnCode() == orca.optim.ReturnCode.TaskFailure
    assert "failing on purpose" in controller.getErrorMessage()
    assert np.all(np.isfinite(controller.getJointTorqueCommand()))

    class WrongBound(GenericConstraint):
        def isBound(self):
            return True

        def onResize(self):
            self.constraintFunction().resize(1, self.getVariableSize())

        def onUpdateConstraintFunction(self, current_time, dt):
            pass

    with pytest.raises(RuntimeError, match=r"isBound\(\) is True but C is 1x9, expected 9x9"):
        controller.addConstraint(WrongBound("wrong_bound", CV.JointTorque))


def test_com_and_joint_torque_tasks_from_python_match_their_equations():
    robot = orca.robot.RobotModel("talos")
    robot.loadModelFromFile("package://example-robot-data/robots/talos_data/robots/talos_reduced.urdf",
                            orca.robot.BaseType.Floating)
    controller = orca.optim.Controller("c", robot)
    com = orca.task.CoMTask("com")
    controller.addTask(com)
    com.pid().setProportionalGain(20.0)
    target = robot.getCenterOfMassPosition() + np.array([0.0, 0.0, 0.05])
    com.setDesired(target, np.zeros(3), np.zeros(3))
    torque = orca.task.JointTorqueTask("torque")
    controller.addTask(torque)
    torque.setWeight(1e-3)
    controller.activateTasksAndConstraints()
    assert controller.update(0.0, 1e-3)
    np.testing.assert_allclose(com.getE(), robot.getCenterOfMassJacobian(), atol=1e-12)
    np.testing.assert_allclose(com.getf(), robot.getCenterOfMassBiasAcc() - 20.0 * (target - robot.getCenterOfMassPosition()),
                               atol=1e-9)
    np.testing.assert_allclose(torque.getf(), np.zeros(robot.getNrOfDegreesOfFreedom()))


def test_contacts_from_yaml_carry_the_weight():
    config = orca.common.ControllerConfiguration.fromString("""
robot:
  urdf_url: package://example-robot-data/robots/talos_data/robots/talos_reduced.urdf
  base_type: floating
controller:
  tasks:
    - {name: com, type: CoMTask, kp: 10}
    - {name: posture, type: JointAccelerationTask, weight: 1.0e-3}
    - {name: wrenches, type: RegularisationTask, control_variable: ExternalWrenches, weight: 1.0e-5}
  constraints:
    - {name: left_foot, type: Contact, contact_frame: left_sole_link, friction_coeff: 0.6,
       contact_rectangle: [-0.08, 0.12, -0.05, 0.05], normal_force_limits: [20, 1500]}
    - {name: right_foot, type: Contact, contact_frame: right_sole_link, friction_coeff: 0.6,
       contact_rectangle: [-0.08, 0.12, -0.05, 0.05], normal_force_limits: [20, 1500]}
""")
    robot, controller = config.robot, config.controller
    n = robot.getNrOfDegreesOfFreedom()
    robot.setRobotState(np.eye(4), np.zeros(n), np.zeros(6), np.zeros(n), np.array([0.0, 0.0, -9.81]))
    controller.activateTasksAndConstraints()
    assert controller.update(0.0, 1e-3), controller.getReturnCode()
    left, right = controller.getConstraint("left_foot"), controller.getConstraint("right_foot")
    assert isinstance(left, orca.constraint.Contact)
    weight = robot.getTotalMass() * 9.81
    # The CoM task asks for no acceleration (the posture task slightly pulls):
    # the feet carry the weight.
    np.testing.assert_allclose(left.getWrench()[2] + right.getWrench()[2], weight, rtol=1e-2)
    # The regularised split of a symmetric robot is symmetric.
    np.testing.assert_allclose(left.getWrench()[2], right.getWrench()[2], rtol=1e-3)


def test_the_humanoid_objects_from_yaml_take_their_keys():
    config = orca.common.ControllerConfiguration.fromString("""
robot:
  urdf_url: package://example-robot-data/robots/talos_data/robots/talos_reduced.urdf
  base_type: floating
controller:
  tasks:
    - {name: torso, type: CartesianTask, selection: [0, 0, 0, 1, 1, 1], servo: {control_frame: torso_2_link}}
    - {name: momentum, type: AngularMomentumTask, kp: 5, desired_momentum: [0, 0, 0.5]}
    - {name: hand_push, type: WrenchTask, frame: gripper_left_base_link, kp: 0.5,
       desired_wrench: [0, 0, -10, 0, 0, 0]}
  constraints:
    - {name: position_limits, type: JointPositionLimitConstraint, max_acceleration: 15}
    - {name: velocity_limits, type: JointVelocityLimitConstraint, max: 2.0}
    - {name: hand_still, type: ContactExistenceConditionConstraint, contact_frame: gripper_left_base_link,
       existence_damping: 3}
    - {name: left_foot, type: Contact, contact_frame: left_sole_link, friction_coeff: 0.7, number_of_faces: 6,
       cone_orientation: [1, 0, 0, 0], normal_force_limits: [10, 1000], existence_damping: 2, ramp_duration: 0.2}
""")
    controller = config.controller
    n = config.robot.getNrOfDegreesOfFreedom()
    assert list(controller.getTask("torso").getSelection()) == [0, 0, 0, 1, 1, 1]
    assert controller.getTask("momentum").pid().getProportionalGain().tolist() == [5.0] * 3
    push = controller.getTask("hand_push")
    assert push.getFrame() == "gripper_left_base_link" and push.getDesired()[2] == -10.0
    assert np.all(controller.getConstraint("position_limits").getMaximumAcceleration() == 15.0)
    np.testing.assert_array_equal(controller.getConstraint("velocity_limits").getMaxLimit(), np.full(n, 2.0))
    assert controller.getConstraint("hand_still").getContactFrame() == "gripper_left_base_link"
    assert controller.getConstraint("left_foot").getRampDuration() == 0.2
    # Two wrenches in X: the push's and the foot's.
    assert controller.getSolution().size == 2 * (n + 6) + 12


def test_lifecycle_callbacks_reach_python():
    robot = panda()
    controller = reach_controller(robot, cpp_posture())
    calls = []
    task = JointAccelerationTask("ramped")
    controller.addTask(task)
    task.setRampDuration(0.002)
    task.onActivationCallback(lambda: calls.append("activation"))
    task.onActivatedCallback(lambda: calls.append("activated"))
    task.onComputeBeginCallback(lambda t, dt: calls.append(("begin", t)))
    controller.onUpdateEndCallback(lambda t, dt: calls.append(("end", t)))
    task.activate()
    for k in range(3):
        assert controller.update(k * 1e-3, 1e-3)
    assert calls[0] == "activation"
    assert "activated" in calls
    assert [c for c in calls if isinstance(c, tuple) and c[0] == "end"] == [("end", 0.0), ("end", 1e-3), ("end", 2e-3)]
    # A callback that raises fails the cycle, it does not escape it.
    task.onComputeBeginCallback(lambda t, dt: 1 / 0)
    assert not controller.update(3e-3, 1e-3)
    assert controller.getReturnCode() == orca.optim.ReturnCode.TaskFailure
    assert "division by zero" in controller.getErrorMessage()
