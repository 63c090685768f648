"""orca.constraint from Python: the dynamics equation alone, soft constraints, and a
constraint written in Python."""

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

from panda_helpers import NDOF, PANDA, Q0, cpp_posture, panda, random_state, reach_controller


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
