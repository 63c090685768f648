"""The Panda of PandaReachScenario, its reach and posture tasks and controller,
shared by the tests of the bindings."""

import numpy as np

import orca
from orca.constraint import JointAccelerationLimitConstraint, JointTorqueLimitConstraint
from orca.task import CartesianTask, JointAccelerationTask

PANDA = "package://example-robot-data/robots/panda_description/urdf/panda.urdf"
HAND = "panda_hand"
# The start posture of examples/cpp/PandaReachScenario.h.
Q0 = np.array([0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785, 0.02])
NDOF = 8  # the Panda: 7 arm joints and its fingers, which move together
KP, KD = 25.0, 10.0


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
