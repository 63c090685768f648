"""The installed package: the CMake prefix it reports and the first bindings."""

import subprocess
import sys
from pathlib import Path

import numpy as np
import pinocchio
import pytest

import orca

PANDA = "package://example-robot-data/robots/panda_description/urdf/panda.urdf"


def test_cmake_prefix_path_finds_orca_and_its_dependencies():
    out = subprocess.run(
        [sys.executable, "-m", "orca", "--cmake-prefix-path"], check=True, capture_output=True, text=True
    ).stdout.strip()
    prefixes = [Path(p) for p in out.split(";")]
    assert (prefixes[0] / "lib" / "cmake" / "orca" / "orcaConfig.cmake").is_file()
    assert (prefixes[0] / "include" / "orca" / "orca.h").is_file()
    assert any((p / "lib" / "cmake" / "pinocchio" / "pinocchioConfig.cmake").is_file() for p in prefixes)
    assert any((p / "lib" / "cmake" / "Eigen3").is_dir() or (p / "share" / "eigen3").is_dir() for p in prefixes)


def reference_model():
    """The same Panda loaded by Pinocchio's own Python bindings (its finger joint 2 follows joint 1)."""
    import cmeel

    robots = Path(cmeel.__file__).resolve().parent.parent / "cmeel.prefix/share/example-robot-data/robots"
    return pinocchio.buildModelFromUrdf(str(robots / "panda_description/urdf/panda.urdf"), mimic=True)


def test_robot_model_dynamics_match_pinocchio():
    robot = orca.robot.RobotModel("panda")
    robot.loadModelFromFile(PANDA)
    n = robot.getNrOfDegreesOfFreedom()
    assert n == 8  # 7 arm joints and the fingers, which move together
    rng = np.random.default_rng(0)
    q = rng.uniform(robot.getJointPosMin(), robot.getJointPosMax())
    v = rng.uniform(-1, 1, n)
    robot.setRobotState(q, v)

    model = reference_model()
    data = model.createData()
    M = pinocchio.crba(model, data, q)
    M = np.triu(M) + np.triu(M, 1).T
    np.testing.assert_allclose(robot.getMassMatrix(), M, atol=1e-10)
    np.testing.assert_allclose(robot.getGeneralizedBiasForces(), pinocchio.nonLinearEffects(model, data, q, v), atol=1e-9)
    pinocchio.framesForwardKinematics(model, data, q)
    hand = model.getFrameId("panda_hand")
    np.testing.assert_allclose(robot.getTransform("panda_hand"), data.oMf[hand].homogeneous, atol=1e-12)


def test_errors_surface_with_their_message():
    robot = orca.robot.RobotModel("panda")
    with pytest.raises(RuntimeError, match="readable file"):
        robot.loadModelFromFile("/nonexistent.urdf")
    robot.loadModelFromFile(PANDA)
    with pytest.raises(RuntimeError, match="unknown frame 'nope'"):
        robot.getTransform("nope")
    # A state is control-loop input: refused with a reason, never raised.
    robot.setRobotState(np.zeros(3), np.zeros(8))
    assert not robot.isStateValid()
    assert "the joint position vector has size 3, expected 8" in robot.getStateError()
