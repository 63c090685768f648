"""Every robot description example-robot-data ships: each loads, on a fixed
and a floating base, or is refused with an error that names it; each that
loads compiles in MuJoCo, with what MuJoCo could not take said; and every
fixed-base robot holds a posture under gravity for 2 s with its own torque
limits (robot_zoo.py)."""

import functools

import pytest

import orca
from orca.mujoco_bridge import MujocoSimulation

import robot_zoo

DESCRIPTIONS = robot_zoo.descriptions()


@functools.cache  # asked at collection and again by a test
def loads(relative):
    try:
        robot_zoo.load(relative)
        return True
    except RuntimeError:
        return False


@pytest.mark.parametrize("relative", DESCRIPTIONS)
def test_every_description_loads_or_is_refused_by_name_and_compiles_in_mujoco(relative):
    robots = []
    for base in (orca.robot.BaseType.Fixed, orca.robot.BaseType.Floating):
        try:
            robots.append(robot_zoo.load(relative, base))
        except RuntimeError as error:
            # Only a description Pinocchio's parser cannot read is refused, and the error says which.
            assert relative in str(error) and "is not a valid URDF" in str(error), str(error)
    if not robots:
        return
    fixed, floating = robots
    assert floating.getNrOfDegreesOfFreedom() == fixed.getNrOfDegreesOfFreedom()
    assert floating.getGeneralizedVelocitySize() == fixed.getNrOfDegreesOfFreedom() + 6
    sim = MujocoSimulation(str(robot_zoo.ROBOTS / relative), fixed.getJointNames(),
                           floating_base=not robot_zoo.is_fixed_base(relative))
    assert sim.model.nu == fixed.getNrOfDegreesOfFreedom()
    assert all(isinstance(change, str) and change for change in sim.adjustments)


def test_some_descriptions_are_refused_and_most_load():
    refused = [relative for relative in DESCRIPTIONS if not loads(relative)]
    # example-robot-data 6: ur3.urdf has no robot name, which the URDF format requires.
    assert len(refused) <= 2, refused
    assert len(DESCRIPTIONS) >= 60


@pytest.mark.parametrize("relative", [r for r in DESCRIPTIONS if robot_zoo.is_fixed_base(r) and loads(r)])
def test_every_fixed_base_robot_holds_a_posture_under_gravity(relative):
    hold = robot_zoo.hold_posture(relative)
    assert hold.failed_cycles == 0
    assert hold.max_error < 1e-3, f"{relative}: {hold.max_error} rad from the posture"
    assert hold.peak_torque_share <= 1.0 + 1e-9
    # A posture the torque limits cannot hold was said so, joint by joint, before another was chosen.
    assert all("needs" in line and "against a limit of" in line for line in hold.refused)
