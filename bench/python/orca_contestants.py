"""orca's side of bench/python/peers.py: the two scenarios' controllers built
through orca's Python bindings, each cycle called from Python.

The controllers are those bench/bench_controller.cc times in C++ (the Panda
of examples/cpp/PandaReachScenario.h, Talos of examples/talos_balance.yaml),
on the eiquadprog backend.
"""

import numpy as np

import orca
from orca.common import CartesianAccelerationPID, ControllerConfiguration
from orca.constraint import (
    JointAccelerationLimitConstraint,
    JointPositionLimitConstraint,
    JointTorqueLimitConstraint,
    JointVelocityLimitConstraint,
)
from orca.optim import Controller, QPSolverImplType, ResolutionStrategy
from orca.task import CartesianTask, JointAccelerationTask

import panda_reach
import talos_balance
from cycles import DT, TrackingError


def qp_size(controller):
    """The size of the QP orca's solver got this cycle, as bench_controller.cc prints it."""
    problem = controller.getSolvedProblem()
    lower, upper = problem.getLowerBound(), problem.getUpperBound()
    equalities = int(np.sum(lower == upper))
    bounded = int(np.sum(np.isfinite(problem.getVariableLowerBound()) | np.isfinite(problem.getVariableUpperBound())))
    return (f"{controller.getSolver().getImplType().name}: {problem.getNumberOfVariables()} variables, "
            f"{equalities} equalities, "
            f"{problem.getNumberOfConstraints() - equalities} inequalities (+{bounded} bounded variables)")


class OrcaPandaReach:
    """The Panda's hand on the moving circle, the posture in its null space,
    torque, acceleration, position and velocity limits; the torques simulated
    by Pinocchio's forward dynamics (untimed)."""

    def __init__(self, urdf_path):
        self.sim = panda_reach.PandaSimulation(urdf_path)
        self.robot = orca.robot.RobotModel("panda")
        self.robot.loadModelFromFile(urdf_path)
        ndof = self.robot.getNrOfDegreesOfFreedom()
        self.robot.setRobotState(self.sim.q, self.sim.v)
        self.start_pose = self.robot.getTransform(panda_reach.HAND)
        self.controller = Controller("controller", self.robot, ResolutionStrategy.OneLevelWeighted,
                                     QPSolverImplType.eiquadprog)
        self.servo = self._add_hand_task()
        self._add_posture_task(ndof)
        self._add_limits(ndof)
        self.controller.activateTasksAndConstraints()
        self.tracking = TrackingError()
        self.tau = np.zeros(ndof)
        self.target = self.start_pose

    def _add_hand_task(self):
        servo = CartesianAccelerationPID("hand_servo")
        servo.setControlFrame(panda_reach.HAND)
        servo.pid().setProportionalGain(panda_reach.HAND_KP)
        servo.pid().setDerivativeGain(panda_reach.HAND_KD)
        servo.setDesiredPose(self.start_pose)
        hand = CartesianTask("reach")
        hand.setWeight(panda_reach.HAND_WEIGHT)
        hand.setServoController(servo)
        self.controller.addTask(hand)
        return servo

    def _add_posture_task(self, ndof):
        posture = JointAccelerationTask("posture")
        posture.setWeight(panda_reach.POSTURE_WEIGHT)
        posture.pid().setProportionalGain(panda_reach.POSTURE_KP)
        posture.pid().setDerivativeGain(panda_reach.POSTURE_KD)
        self.controller.addTask(posture)
        posture.setDesired(panda_reach.HOME, np.zeros(ndof), np.zeros(ndof))

    def _add_limits(self, ndof):
        self.controller.addConstraint(JointTorqueLimitConstraint("torque_limits"))
        acceleration = JointAccelerationLimitConstraint("acceleration_limits")
        self.controller.addConstraint(acceleration)
        acceleration.setLimits(np.full(ndof, -panda_reach.MAX_ACCELERATION), np.full(ndof, panda_reach.MAX_ACCELERATION))
        for limit in (JointPositionLimitConstraint("position_limits"), JointVelocityLimitConstraint("velocity_limits")):
            self.controller.addConstraint(limit)
            limit.setMaximumAcceleration(panda_reach.MAX_ACCELERATION)

    def before(self, t):
        self.target = panda_reach.hand_target(self.start_pose, t)
        self.servo.setDesiredPose(self.target)

    def cycle(self, t):
        self.robot.setRobotState(self.sim.q, self.sim.v)
        ok = self.controller.update(t, DT)
        self.tau = self.controller.getJointTorqueCommand()
        return ok

    def after(self, dt):
        # The hand where this cycle's state put it (the model was updated by the cycle).
        self.tracking.add(self.target[:3, 3], self.robot.getTransform(panda_reach.HAND)[:3, 3])
        self.sim.step(self.tau, dt)

    def qp_size(self):
        return qp_size(self.controller)


class OrcaTalosBalance:
    """Talos on two contacts, its CoM swaying, the state following the
    controller's own accelerations (bench/TalosBalanceBench.h)."""

    def __init__(self, yaml_path):
        configuration = ControllerConfiguration.fromString(talos_balance.controller_yaml(yaml_path, "eiquadprog"))
        self.robot = configuration.robot
        self.controller = configuration.controller
        self.state = talos_balance.FloatingBaseState(
            orca.robot.resolvePackageUri(self.robot.getUrdfUrl()), np.array(configuration.home_posture))
        self._prepare_state()
        self.robot.setRobotState(*self.measured)
        self.com_start = self.robot.getCenterOfMassPosition()
        self.com = self.controller.getTask("com")
        self.controller.activateTasksAndConstraints()
        self.tracking = TrackingError()
        self.reference = None

    def _prepare_state(self):
        """The state as orca takes it: the base's pose and its velocity in
        world axes (from Pinocchio's configuration, outside the timed part:
        an estimator would hand it over in this form)."""
        world_H_base, base_velocity, joint_pos, joint_vel = self.state.world_aligned()
        self.measured = (np.asfortranarray(world_H_base), joint_pos, base_velocity, joint_vel, talos_balance.GRAVITY)

    def before(self, t):
        self.reference = talos_balance.com_reference(self.com_start, t)
        self.com.setDesired(*self.reference)

    def cycle(self, t):
        self.robot.setRobotState(*self.measured)
        ok = self.controller.update(t, DT)
        self.tau = self.controller.getJointTorqueCommand()
        return ok

    def after(self, dt):
        self.tracking.add(self.reference[0], self.robot.getCenterOfMassPosition())
        self.state.follow(self.controller.getSolution()[:self.state.model.nv], dt)
        self._prepare_state()

    def qp_size(self):
        return qp_size(self.controller)
