"""orca.robot from Python: package URIs, and the Panda's RobotModel against Pinocchio."""

from pathlib import Path

import numpy as np
import pinocchio
import pytest

import orca

from panda_helpers import HAND, NDOF, PANDA, Q0, panda, random_state


def test_package_uris_resolve():
    path = orca.robot.resolvePackageUri(PANDA)
    assert Path(path).is_file() and path.endswith("panda.urdf")
    assert any(Path(root).is_dir() for root in orca.robot.packageSearchRoots())
    with pytest.raises(RuntimeError, match="no-such-package"):
        orca.robot.resolvePackageUri("package://no-such-package/robot.urdf")


def test_robot_model_matches_pinocchio(reference):
    model, data = reference
    q, v = random_state(2)
    robot = panda(q, v)

    assert robot.getNrOfDegreesOfFreedom() == model.nv == NDOF
    # The driven joints: all but the mimic one (panda_finger_joint2 follows panda_finger_joint1).
    assert robot.getJointNames() == [name for joint, name in zip(model.joints[1:], model.names[1:]) if joint.nv > 0]
    np.testing.assert_array_equal(robot.getJointPos(), q)
    np.testing.assert_array_equal(robot.getJointVel(), v)
    np.testing.assert_allclose(robot.getJointPosMin(), model.lowerPositionLimit)
    np.testing.assert_allclose(robot.getJointPosMax(), model.upperPositionLimit)
    np.testing.assert_allclose(robot.getJointVelMax(), model.velocityLimit)
    np.testing.assert_allclose(robot.getJointTorqueMax(), model.effortLimit)
    assert robot.getTotalMass() == pytest.approx(pinocchio.computeTotalMass(model))

    M = pinocchio.crba(model, data, q)
    M = np.triu(M) + np.triu(M, 1).T
    np.testing.assert_allclose(robot.getMassMatrix(), M, atol=1e-10)
    nle = pinocchio.nonLinearEffects(model, data, q, v)
    np.testing.assert_allclose(robot.getGeneralizedBiasForces(), nle, atol=1e-9)
    gravity = pinocchio.computeGeneralizedGravity(model, data, q)
    np.testing.assert_allclose(robot.getGeneralizedGravityTorques(), gravity, atol=1e-9)
    np.testing.assert_allclose(robot.getCenterOfMassPosition(), pinocchio.centerOfMass(model, data, q), atol=1e-12)

    pinocchio.forwardKinematics(model, data, q, v, np.zeros(NDOF))
    pinocchio.computeJointJacobians(model, data, q)
    pinocchio.updateFramePlacements(model, data)
    frame = model.getFrameId(HAND)
    index = robot.getFrameIndex(HAND)
    assert robot.getFrameNames()[index] == HAND
    world = pinocchio.ReferenceFrame.LOCAL_WORLD_ALIGNED
    J = pinocchio.getFrameJacobian(model, data, frame, world)
    bias = pinocchio.getFrameClassicalAcceleration(model, data, frame, world).vector
    velocity = pinocchio.getFrameVelocity(model, data, frame, world).vector
    # Frame queries by name and by index are both reachable and agree.
    for key in (HAND, index):
        np.testing.assert_allclose(robot.getTransform(key), data.oMf[frame].homogeneous, atol=1e-12)
        np.testing.assert_allclose(robot.getFrameFreeFloatingJacobian(key), J, atol=1e-12)
        np.testing.assert_allclose(robot.getFrameBiasAcc(key), bias, atol=1e-10)
        np.testing.assert_allclose(robot.getFrameVelocity(key), velocity, atol=1e-12)


def test_robot_getters_are_copies_not_views():
    robot = panda()
    M = robot.getMassMatrix()
    M[:] = 0.0
    assert np.all(np.diag(robot.getMassMatrix()) > 0.0)
    q_before = robot.getJointPos()
    robot.setRobotState(Q0 + 0.1, np.zeros(NDOF))
    np.testing.assert_array_equal(q_before, Q0)


DOUBLE_PENDULUM = "package://example-robot-data/robots/double_pendulum_description/urdf/double_pendulum.urdf"


def test_limits_a_description_leaves_unset_are_read_as_absent_and_said(tmp_path, capsys):
    """double_pendulum.urdf writes effort="0", velocity="0" and lower = upper on both
    joints: read literally, it would be commanded no torque and fall. Read as absent,
    and said (C++, Python, orca check), the pendulum holds a posture in MuJoCo."""
    from orca.mujoco_bridge import MujocoSimulation

    robot = orca.robot.RobotModel()
    robot.loadModelFromFile(DOUBLE_PENDULUM)
    warnings = robot.getLoadWarnings()
    assert len(warnings) == 6
    assert any("joint1" in w and 'effort="0"' in w and "no torque limit" in w for w in warnings)
    assert np.all(np.isinf(robot.getJointTorqueMax()))

    config = tmp_path / "pendulum.yaml"
    config.write_text(f"""robot: {{urdf_url: "{DOUBLE_PENDULUM}"}}
controller:
  tasks:
    - {{name: posture, type: JointAccelerationTask, kp: 100, kd: 20, desired_position: [0.5, -0.8]}}
  constraints:
    - {{name: torque_limits, type: JointTorqueLimitConstraint}}
""")
    from orca import cli

    assert cli.main(["check", str(config)]) == 0
    printed = capsys.readouterr().out
    assert printed.count("warning: joint '") == 6 and "valid" in printed

    configuration = orca.common.ControllerConfiguration.fromFile(str(config))
    robot, controller = configuration.robot, configuration.controller
    home = np.array([0.5, -0.8])
    sim = MujocoSimulation(DOUBLE_PENDULUM, robot.getJointNames(), floor=False)
    sim.set_state(home)
    controller.activateTasksAndConstraints()
    dt = 0.001
    for k in range(2000):
        sim.send_state_to(robot)
        assert controller.update(k * dt, dt), controller.getReturnCode()
        sim.step(controller.getJointTorqueCommand(), dt)
    q, _ = sim.joint_state()
    assert np.abs(q - home).max() < 1e-3, q
    # The command holds the pendulum against gravity: not the zero torque the
    # description's letter would have allowed.
    assert np.abs(controller.getJointTorqueCommand()).max() > 0.05


def test_a_link_named_as_a_joint_is_the_frame_meant():
    """Pinocchio makes two frames of a name a link and a joint share; the link's is meant."""
    xml = """<robot name="same_names"><link name="base"/>
      <link name="arm"><inertial><origin xyz="0.3 0 0"/><mass value="1"/>
        <inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial></link>
      <joint name="arm" type="revolute"><parent link="base"/><child link="arm"/><origin xyz="0 0 0.5"/>
        <axis xyz="0 0 1"/><limit effort="10" velocity="2" lower="-2" upper="2"/></joint></robot>"""
    robot = orca.robot.RobotModel()
    robot.loadModelFromString(xml)
    model = pinocchio.buildModelFromXML(xml)
    assert [f.name for f in model.frames].count("arm") == 2
    link = model.getFrameId("arm", pinocchio.FrameType.BODY)
    assert robot.getFrameIndex("arm") == link
    robot.setRobotState(np.array([0.7]), np.array([0.0]))
    np.testing.assert_allclose(robot.getTransform("arm")[:3, 3], [0.0, 0.0, 0.5], atol=1e-12)
