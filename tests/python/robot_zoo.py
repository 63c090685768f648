"""Every robot description that example-robot-data ships, and a posture hold
for the fixed-base ones: shared by test_every_robot.py and, run as a script,
printing the table of docs/robots.md:

    python tests/python/robot_zoo.py
"""

from __future__ import annotations

import dataclasses
import sys
from pathlib import Path

import numpy as np

import orca
from orca.mujoco_bridge import MujocoSimulation

ROBOTS = Path(orca.robot.resolvePackageUri("package://example-robot-data/robots"))

# The descriptions of robots bolted to the ground (arms, hands, pendulums);
# the others (legged, flying, on wheels) have a floating base.
FIXED_BASE_DIRECTORIES = (
    "allegro_hand_description", "asr_twodof_description", "baxter_description", "double_pendulum_description",
    "finger_edu_description", "kinova_description", "panda_description", "so_arm_description", "ur_description",
    "xarm_description", "z1_description",
)
FIXED_BASE_FILES = ("talos_data/robots/talos_left_arm.urdf",)

# What the posture may ask of a joint's torque limit against gravity: the
# rest is the servo's margin.
GRAVITY_SHARE = 0.8
HOLD_SECONDS = 2.0
DT = 0.001


def descriptions():
    """Every URDF under example-robot-data's robots, relative to it."""
    return sorted(str(path.relative_to(ROBOTS)) for path in ROBOTS.rglob("*.urdf"))


def is_fixed_base(relative):
    return relative.split("/")[0] in FIXED_BASE_DIRECTORIES or relative in FIXED_BASE_FILES


def load(relative, base=orca.robot.BaseType.Fixed):
    robot = orca.robot.RobotModel()
    robot.loadModelFromFile(str(ROBOTS / relative), base)
    return robot


def _neutral(robot):
    """Zero for every joint, or the middle of its range where zero is outside it."""
    low, high = robot.getJointPosMin(), robot.getJointPosMax()
    q = np.zeros(robot.getNrOfDegreesOfFreedom())
    outside = (q < low) | (q > high)
    q[outside] = (low[outside] + high[outside]) / 2.0
    return q


def _candidates(robot, count=20):
    """The neutral posture, then postures drawn within the joint limits."""
    yield "neutral", _neutral(robot)
    rng = np.random.default_rng(0)
    low = np.where(np.isfinite(robot.getJointPosMin()), robot.getJointPosMin(), -np.pi)
    high = np.where(np.isfinite(robot.getJointPosMax()), robot.getJointPosMax(), np.pi)
    for k in range(count):
        yield f"drawn #{k + 1}", rng.uniform(low, high)


def _gravity_excess(robot, q):
    """The joints whose torque limit cannot hold q against gravity, as sentences."""
    n = robot.getNrOfDegreesOfFreedom()
    robot.setRobotState(q, np.zeros(n))
    gravity, limit = robot.getGeneralizedGravityTorques(), robot.getJointTorqueMax()
    names = robot.getJointNames()
    return [f"'{names[i]}' needs {abs(gravity[i]):.3g} N.m against a limit of {limit[i]:.3g}"
            for i in range(n) if abs(gravity[i]) > GRAVITY_SHARE * limit[i]]


@dataclasses.dataclass
class Hold:
    description: str
    dof: int
    posture: str
    refused: list  # why the postures tried before were not held (gravity against the limits)
    failed_cycles: int
    max_error: float  # rad or m, at the end
    peak_torque_share: float  # the largest |tau| / tau_max over the run
    adjustments: list  # what MuJoCo could not take as it is (see orca.mujoco_spec)


def hold_posture(relative):
    """Holds a posture of a fixed-base robot for HOLD_SECONDS in MuJoCo, with a
    posture task and the description's torque limits."""
    robot = load(relative)
    n = robot.getNrOfDegreesOfFreedom()
    refused = []
    for name, q in _candidates(robot):
        excess = _gravity_excess(robot, q)
        if not excess:
            break
        refused.append(f"{name}: " + "; ".join(excess))
    else:
        raise AssertionError(f"{relative}: no posture tried can be held: {refused}")

    controller = orca.optim.Controller("hold", robot, orca.optim.ResolutionStrategy.OneLevelWeighted,
                                       orca.optim.QPSolverImplType.eiquadprog)
    posture = orca.task.JointAccelerationTask("posture")
    controller.addTask(posture)
    posture.pid().setProportionalGain(400.0)
    posture.pid().setDerivativeGain(40.0)
    posture.setDesired(q, np.zeros(n), np.zeros(n))
    controller.addConstraint(orca.constraint.JointTorqueLimitConstraint("torque_limits"))
    controller.activateTasksAndConstraints()

    sim = MujocoSimulation(str(ROBOTS / relative), robot.getJointNames(), floor=False)
    sim.set_state(q)
    limits = robot.getJointTorqueMax()
    failed, peak = 0, 0.0
    for k in range(int(round(HOLD_SECONDS / DT))):
        sim.send_state_to(robot)
        failed += not controller.update(k * DT, DT)
        torque = controller.getJointTorqueCommand()
        peak = max(peak, float(np.max(np.abs(torque) / limits)))
        sim.step(torque, DT)
    joint_pos, _ = sim.joint_state()
    return Hold(relative, n, name, refused, failed, float(np.max(np.abs(joint_pos - q))), peak,
                list(sim.adjustments))


def main():
    print("| description | dof | posture held | final error [mrad] | peak torque / limit | MuJoCo adjustments |")
    print("|---|---|---|---|---|---|")
    for relative in descriptions():
        if not is_fixed_base(relative):
            continue
        try:
            hold = hold_posture(relative)
        except RuntimeError as error:  # a description Pinocchio refuses
            reason = str(error).splitlines()[0].split(" is ", 1)[-1]  # without the file's path
            print(f"| `{relative}` | - | refused: {reason} | | | |")
            continue
        posture = hold.posture + (f" ({len(hold.refused)} refused before)" if hold.refused else "")
        print(f"| `{relative}` | {hold.dof} | {posture} | {1e3 * hold.max_error:.3f} | "
              f"{hold.peak_torque_share:.2f} | {len(hold.adjustments)} |", flush=True)
        for line in hold.refused:
            print(f"  refused {line}", file=sys.stderr)
    print()
    print("| description | dof | MuJoCo adjustments |")
    print("|---|---|---|")
    for relative in descriptions():
        if is_fixed_base(relative):
            continue
        robot = orca.robot.RobotModel()
        robot.loadModelFromFile(str(ROBOTS / relative), orca.robot.BaseType.Floating)
        sim = MujocoSimulation(str(ROBOTS / relative), robot.getJointNames(), floating_base=True)
        print(f"| `{relative}` | {robot.getNrOfDegreesOfFreedom()} | {len(sim.adjustments)} |", flush=True)


if __name__ == "__main__":
    main()
