"""orca.optim from Python: the optimisation vector's layout, the controller on the Panda,
the solvers, the fallback and the resolution strategies."""

import numpy as np
import pinocchio
import pytest

import orca
from orca.constraint import DynamicsEquationConstraint
from orca.optim import ControlVariable as CV
from orca.task import GenericTask

from panda_helpers import NDOF, Q0, cpp_posture, panda, reach_controller, reach_task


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
    with pytest.raises(RuntimeError, match="expected 8 values"):
        controller.setTorqueRateLimit(np.ones(3))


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


@pytest.mark.parametrize("solver", list(orca.optim.QPSolverImplType))
def test_every_backend_solves_weights_spread_from_1_to_1e8(solver):
    """A priority emulated by weights: the hand's task at weight w over a posture
    at weight 1, w from 1 to 1e8. Every backend solves every cycle, and the
    hand's residual ||E x + f|| falls as its weight grows (ProxQP ran out of
    iterations at 1e8 with an absolute tolerance only)."""
    residuals = []
    for weight in (1.0, 1e2, 1e4, 1e6, 1e8):
        robot = panda(Q0, np.linspace(-0.3, 0.3, NDOF))
        controller = orca.optim.Controller("c", robot, orca.optim.ResolutionStrategy.OneLevelWeighted, solver)
        hand = reach_task(robot)
        hand.setWeight(weight)
        controller.addTask(hand)
        posture = cpp_posture(Q0 + 0.3)  # a posture the reach cannot keep
        controller.addTask(posture)
        controller.addConstraint(orca.constraint.JointTorqueLimitConstraint("torque_limits"))
        controller.activateTasksAndConstraints()
        for k in range(5):
            assert controller.update(k * 1e-3, 1e-3), (weight, controller.getReturnCode())
        segment = controller.getControlVariableMapping().getSegment(hand.getControlVariable())
        x = controller.getSolution()[segment.start:segment.start + segment.size]
        residuals.append(np.linalg.norm(hand.getE() @ x + hand.getf()))
    print(solver, "hand residuals:", ["%.2e" % r for r in residuals])
    assert all(later < 0.2 * earlier for earlier, later in zip(residuals, residuals[1:]))
