"""orca::Error from Python: configuration mistakes raise RuntimeError with a message
naming the object and what was expected."""

import numpy as np
import pytest

import orca
from orca.constraint import JointTorqueLimitConstraint
from orca.task import CartesianTask, JointAccelerationTask

from panda_helpers import panda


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
    with pytest.raises(RuntimeError, match="expected 8"):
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
