"""orca.task from Python: the C++ tasks, their lifecycle, and tasks written in Python."""

import gc
import weakref

import numpy as np
import pytest

import orca
from orca.constraint import GenericConstraint
from orca.optim import ControlVariable as CV
from orca.task import CartesianTask, GenericTask, JointAccelerationTask, RegularisationTask

from panda_helpers import HAND, KD, KP, NDOF, Q0, cpp_posture, panda, random_state, reach_controller


def test_regularisation_task_builds_each_instantiation():
    for variable in [CV.X, CV.JointAcceleration, CV.JointTorque, CV.GeneralisedTorque, CV.ExternalWrenches]:
        task = RegularisationTask("r", variable)
        assert isinstance(task, GenericTask)
        assert task.getControlVariable() == variable
        assert type(task).__name__ == "_RegularisationTask_" + variable.name
    assert RegularisationTask("r").getControlVariable() == CV.X
    with pytest.raises(RuntimeError, match="no regularisation on Composite; expected one of X, "):
        RegularisationTask("r", CV.Composite)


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


def test_python_task_errors_surface_with_their_message():
    controller = orca.optim.Controller("c", panda())

    class WrongColumns(GenericTask):
        def onResize(self):
            self.euclidianNorm().resize(3, 2)

        def onUpdateAffineFunction(self, current_time, dt):
            pass

    with pytest.raises(RuntimeError, match=r"task 'wrong': after onResize, E is 3x2, expected 8 columns"):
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

    with pytest.raises(RuntimeError, match=r"isBound\(\) is True but C is 1x8, expected 8x8"):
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
