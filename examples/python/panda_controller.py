"""The Panda reaching controller of examples/panda_reach.yaml, built in Python.

    python examples/python/panda_controller.py
"""

import numpy as np

import orca
from orca.common import CartesianAccelerationPID
from orca.constraint import JointAccelerationLimitConstraint, JointTorqueLimitConstraint
from orca.optim import Controller, QPSolverImplType, ResolutionStrategy
from orca.task import CartesianTask, JointAccelerationTask

HOME = np.array([0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785, 0.02])


def build_panda_controller():
    """(robot, controller) with a hand task, a posture task, torque and acceleration limits."""
    robot = orca.robot.RobotModel("panda")
    robot.loadModelFromFile("package://example-robot-data/robots/panda_description/urdf/panda.urdf")
    robot.setRobotState(HOME, np.zeros(8))
    controller = Controller("panda_controller", robot, ResolutionStrategy.OneLevelWeighted, QPSolverImplType.eiquadprog)

    servo = CartesianAccelerationPID("hand_servo")
    servo.setControlFrame("panda_hand")
    servo.pid().setProportionalGain(200.0)
    servo.pid().setDerivativeGain(28.0)
    hand = CartesianTask("hand")
    hand.setServoController(servo)
    controller.addTask(hand)

    posture = JointAccelerationTask("posture")
    posture.setWeight(1e-4)
    posture.pid().setProportionalGain(25.0)
    posture.pid().setDerivativeGain(10.0)
    controller.addTask(posture)
    posture.setDesired(HOME, np.zeros(8), np.zeros(8))

    controller.addConstraint(JointTorqueLimitConstraint("torque_limits"))
    acceleration_limits = JointAccelerationLimitConstraint("acceleration_limits")
    controller.addConstraint(acceleration_limits)
    ndof = robot.getNrOfDegreesOfFreedom()
    acceleration_limits.setLimits(np.full(ndof, -15.0), np.full(ndof, 15.0))
    return robot, controller


if __name__ == "__main__":
    robot, controller = build_panda_controller()
    controller.activateTasksAndConstraints()
    target = robot.getTransform("panda_hand")
    target[:3, 3] += [0.1, 0.1, -0.1]
    controller.getTask("hand").servoController().setDesired(target, np.zeros(6), np.zeros(6))
    assert controller.update(0.0, 0.001), controller.getReturnCode()
    print("torque command:", np.round(controller.getJointTorqueCommand(), 3))
