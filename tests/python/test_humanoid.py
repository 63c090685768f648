"""Talos in MuJoCo (balance, pushes, one leg) and joint limits the controller alone keeps."""

from pathlib import Path

import numpy as np
import pytest

import orca
from orca.mujoco_bridge import MujocoSimulation
from orca.scenario import Scenario

EXAMPLES = Path(__file__).resolve().parents[2] / "examples"
ARM = slice(0, 7)  # the Panda's arm joints, before its two fingers


@pytest.fixture(scope="module")
def balance():
    scenario = Scenario.from_file(EXAMPLES / "talos_balance.yaml")
    return scenario, scenario.run()


@pytest.fixture(scope="module")
def one_leg():
    scenario = Scenario.from_file(EXAMPLES / "talos_one_leg.yaml")
    return scenario, scenario.run()


def _within_limits(result):
    assert np.all(np.abs(result.torque) <= result.torque_limit + 1e-9)
    # MuJoCo's end stops are soft: a joint resting on one may sit a few
    # microradians past it; none of these scenarios goes near a limit.
    assert result.metrics()["max_joint_position_limit_violation"] < 1e-4


def test_talos_balance_stays_up_tracks_its_com_and_keeps_its_feet(balance):
    scenario, result = balance
    metrics = result.metrics()
    assert metrics["solve_failures"] == 0
    # Up the whole time: the CoM starts 0.88 m high and stays within a centimetre of that.
    assert metrics["min_com_height"] > 0.87
    assert metrics["com_error_max_outside_pushes"] < 0.01
    # It did move: every CoM waypoint (over the left foot, the right one, the middle) reached.
    waypoints = [w for w in metrics["waypoints"] if w["task"] == "com"]
    assert len(waypoints) == 3
    assert all(w["position_error"] < 5e-3 for w in waypoints), waypoints
    # The pushes happened, and were taken.
    assert [abs(p["force"][1]) for p in metrics["pushes"]] == [120.0, 120.0]
    assert all(drift < 1e-3 for drift in metrics["contact_drift_max"].values()), metrics["contact_drift_max"]
    _within_limits(result)


def test_the_pushes_really_disturb_the_robot(balance):
    # Outside the pushes the CoM error is a few millimetres; during them it
    # grows: the push is felt, and recovered from.
    scenario, result = balance
    outside = result.outside_pushes()
    assert result.com_error[~outside].max() > 1.5 * result.com_error[outside].max()


def test_talos_one_leg_lifts_the_foot_and_puts_it_back(one_leg):
    scenario, result = one_leg
    metrics = result.metrics()
    assert metrics["solve_failures"] == 0
    assert metrics["min_com_height"] > 0.87
    left = result.contact_names.index("left_foot")
    z = result.contact_position[:, left, 2]
    lifted = z.max() - z[0]
    assert abs(lifted - 0.05) < 3e-3, f"lifted by {lifted} m, commanded 0.05 m"
    assert abs(z[-1] - z[0]) < 1e-3
    # Released, then made again, with the torque continuous across both
    # switches (documented bound: 5 N.m per 1 ms cycle; measured 1.4 and 2.0).
    switches = metrics["contact_switches"]
    assert [s["activate"] for s in switches] == [False, True]
    assert all(s["max_torque_step"] < 5.0 for s in switches), switches
    # The standing foot never slipped, the left one neither while it was down.
    assert all(drift < 1e-3 for drift in metrics["contact_drift_max"].values()), metrics["contact_drift_max"]
    _within_limits(result)


def _panda_against_its_limits(solver):
    robot = orca.robot.RobotModel("panda")
    robot.loadModelFromFile("package://example-robot-data/robots/panda_description/urdf/panda.urdf")
    controller = orca.optim.Controller("limits", robot, orca.optim.ResolutionStrategy.OneLevelWeighted, solver)
    n = robot.getNrOfDegreesOfFreedom()
    capacity = 10.0
    for limit in (orca.constraint.JointPositionLimitConstraint("position_limits"),
                  orca.constraint.JointVelocityLimitConstraint("velocity_limits")):
        limit.setMaximumAcceleration(capacity)
        controller.addConstraint(limit)
    # MuJoCo clips the torques to the URDF's efforts: the QP must know them.
    controller.addConstraint(orca.constraint.JointTorqueLimitConstraint("torque_limits"))
    acceleration = orca.constraint.JointAccelerationLimitConstraint("acceleration_limits")
    controller.addConstraint(acceleration)
    acceleration.setLimits(np.full(n, -capacity), np.full(n, capacity))
    posture = orca.task.JointAccelerationTask("posture")
    controller.addTask(posture)
    posture.pid().setProportionalGain(400.0)
    posture.pid().setDerivativeGain(5.0)
    return robot, controller, posture, capacity


def test_joints_driven_beyond_their_limits_never_cross_them_in_mujoco():
    robot, controller, posture, capacity = _panda_against_its_limits(orca.optim.QPSolverImplType.eiquadprog)
    n = robot.getNrOfDegreesOfFreedom()
    q_min, q_max, v_max = (np.asarray(a) for a in (robot.getJointPosMin(), robot.getJointPosMax(),
                                                    robot.getJointVelMax()))
    sim = MujocoSimulation(robot.getUrdfUrl(), robot.getJointNames(), False, 0.001, floor=False, joint_limits=False)
    rng = np.random.default_rng(8)
    closest = np.inf
    for run in range(4):
        # A random start inside the limits from which braking at the capacity can stop in range.
        q = rng.uniform(q_min, q_max)
        room = np.where(rng.random(n) < 0.5, q_max - q, q - q_min)
        speed = np.minimum(v_max, np.sqrt(2 * capacity * room)) * rng.uniform(0, 1, n)
        qd = np.where(room == q_max - q, speed, -speed)
        sim.set_state(q, qd)
        beyond = q_max + 1.0 if run % 2 else q_min - 1.0
        posture.setDesired(beyond, np.zeros(n), np.zeros(n))
        controller.activateTasksAndConstraints()
        for k in range(1500):
            sim.send_state_to(robot)
            assert controller.update(k * 1e-3, 1e-3), orca.optim.toString(controller.getReturnCode())
            sim.step(controller.getJointTorqueCommand(), 1e-3)
            # The arm's seven joints: MuJoCo ties the two fingers with an
            # equality (the URDF's mimic joint) that the controller's model
            # does not have, so the fingers are not the controller's alone.
            q_sim = sim.joint_state()[0][ARM]
            assert np.all(q_sim <= q_max[ARM] + 1e-6) and np.all(q_sim >= q_min[ARM] - 1e-6), (run, k, q_sim)
            closest = min(closest, np.min(q_max[ARM] - q_sim), np.min(q_sim - q_min[ARM]))
    # The joints were pressed against their limits: the bounds did the work.
    assert closest < 2e-3
