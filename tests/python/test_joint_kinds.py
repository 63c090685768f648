"""Every joint kind a URDF holds, against Pinocchio's own algorithms.

orca computes trees of one-dof and free joints with its own passes, a tree
with a planar joint with Pinocchio's algorithms, and folds <mimic> joints
into their leaders' columns. Each quantity it gives is checked here against
Pinocchio's Python bindings on the same description; a mimic joint also
against the model that keeps the follower as a joint of its own, reduced by
the coupling.
"""

from pathlib import Path

import cmeel
import numpy as np
import pinocchio as pin
import pytest

import orca

ROBOTS = Path(cmeel.__file__).resolve().parent.parent / "cmeel.prefix/share/example-robot-data/robots"
PANDA = ROBOTS / "panda_description/urdf/panda.urdf"


def _link(name, mass, com=(0.0, 0.0, 0.0)):
    return (f'<link name="{name}"><inertial><origin xyz="{com[0]} {com[1]} {com[2]}"/><mass value="{mass}"/>'
            f'<inertia ixx="0.02" iyy="0.03" izz="0.04" ixy="0.001" ixz="0.002" iyz="0.003"/></inertial></link>')


def _arm_on(root_joint_type):
    """A two-link arm on a root joint of the given kind, with limits everywhere."""
    return f"""<robot name="arm_on_{root_joint_type}">
  <link name="world"/>
  {_link("base", 3.0, (0.1, 0.0, 0.05))}
  {_link("upper", 1.5, (0.0, 0.0, 0.2))}
  {_link("lower", 0.8, (0.2, 0.0, 0.0))}
  <joint name="root" type="{root_joint_type}"><parent link="world"/><child link="base"/>
    <origin xyz="0.1 -0.2 0.3" rpy="0.1 0.2 0.3"/><axis xyz="0 0 1"/>
    <limit effort="100" velocity="2" lower="-1" upper="1"/></joint>
  <joint name="shoulder" type="revolute"><parent link="base"/><child link="upper"/>
    <origin xyz="0.05 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/><limit effort="50" velocity="3" lower="-2" upper="2"/></joint>
  <joint name="elbow" type="revolute"><parent link="upper"/><child link="lower"/>
    <origin xyz="0 0 0.4" rpy="0.3 0 0"/><axis xyz="0.6 0 0.8"/><limit effort="20" velocity="3" lower="-2" upper="2"/></joint>
</robot>"""


def _pinocchio_configuration(model, joint_pos, base_pose=None):
    """Pinocchio's q from orca's joint positions (one per dof), written out here from
    the documented coordinates: a planar joint's (x, y, theta), a free joint's
    (translation, rotation vector)."""
    q = pin.neutral(model)
    if base_pose is not None:
        q[:7] = pin.SE3ToXYZQUAT(base_pose)
    first = 2 if base_pose is not None else 1
    dof = 0
    for joint in list(model.joints)[first:]:
        kind, iq = joint.shortname(), joint.idx_q
        if kind == "JointModelMimic":
            continue
        if kind == "JointModelPlanar":
            x, y, theta = joint_pos[dof:dof + 3]
            q[iq:iq + 4] = [x, y, np.cos(theta), np.sin(theta)]
        elif kind == "JointModelFreeFlyer":
            q[iq:iq + 7] = pin.SE3ToXYZQUAT(pin.SE3(pin.exp3(joint_pos[dof + 3:dof + 6]), joint_pos[dof:dof + 3]))
        elif joint.nq == 2:
            q[iq:iq + 2] = [np.cos(joint_pos[dof]), np.sin(joint_pos[dof])]
        else:
            q[iq] = joint_pos[dof]
        dof += joint.nv
    return q


def _expect_same_as_pinocchio(robot, model, q, v, frames):
    """orca's mass matrix, bias and gravity forces, CoM, centroidal momentum and each
    frame's Jacobian, velocity and bias acceleration (world-aligned, at the frame's
    origin) against Pinocchio's at the same state."""
    data = model.createData()
    M = pin.crba(model, data, q)
    M = np.triu(M) + np.triu(M, 1).T
    np.testing.assert_allclose(robot.getMassMatrix(), M, atol=1e-10)
    np.testing.assert_allclose(robot.getGeneralizedBiasForces(), pin.nonLinearEffects(model, data, q, v), atol=1e-10)
    np.testing.assert_allclose(robot.getGeneralizedGravityTorques(), pin.computeGeneralizedGravity(model, data, q),
                               atol=1e-10)
    np.testing.assert_allclose(robot.getCenterOfMassPosition(), pin.centerOfMass(model, data, q), atol=1e-12)
    np.testing.assert_allclose(robot.getCenterOfMassJacobian(), pin.jacobianCenterOfMass(model, data, q), atol=1e-10)
    pin.ccrba(model, data, q, v)
    np.testing.assert_allclose(robot.getCentroidalMomentumMatrix(), data.Ag, atol=1e-10)
    np.testing.assert_allclose(robot.getCentroidalMomentum(), data.hg.vector, atol=1e-10)
    pin.computeCentroidalMomentumTimeVariation(model, data, q, v, np.zeros(model.nv))
    np.testing.assert_allclose(robot.getCentroidalMomentumBiasRate(), data.dhg.vector, atol=1e-9)

    pin.forwardKinematics(model, data, q, v, np.zeros(model.nv))
    pin.computeJointJacobians(model, data, q)
    pin.updateFramePlacements(model, data)
    for frame in frames:
        fid = model.getFrameId(frame)
        np.testing.assert_allclose(robot.getTransform(frame), data.oMf[fid].homogeneous, atol=1e-12)
        J = pin.getFrameJacobian(model, data, fid, pin.LOCAL_WORLD_ALIGNED)
        np.testing.assert_allclose(robot.getFrameFreeFloatingJacobian(frame), J, atol=1e-10)
        np.testing.assert_allclose(robot.getFrameVelocity(frame),
                                   pin.getFrameVelocity(model, data, fid, pin.LOCAL_WORLD_ALIGNED).vector, atol=1e-10)
        np.testing.assert_allclose(
            robot.getFrameBiasAcc(frame),
            pin.getFrameClassicalAcceleration(model, data, fid, pin.LOCAL_WORLD_ALIGNED).vector, atol=1e-10)


@pytest.mark.parametrize("kind, names, pinocchio_path", [
    ("planar", ["root_x", "root_y", "root_theta"], True),
    ("floating", ["root_x", "root_y", "root_z", "root_rx", "root_ry", "root_rz"], False),
    ("revolute", ["root"], False),
])
@pytest.mark.parametrize("base", [orca.robot.BaseType.Fixed, orca.robot.BaseType.Floating])
def test_a_joint_of_every_kind_is_computed_as_pinocchio_computes_it(kind, names, pinocchio_path, base):
    xml = _arm_on(kind)
    robot = orca.robot.RobotModel()
    robot.loadModelFromString(xml, base)
    floating = base == orca.robot.BaseType.Floating
    model = (pin.buildModelFromXML(xml, pin.JointModelFreeFlyer()) if floating else pin.buildModelFromXML(xml))
    assert robot.getJointNames() == names + ["shoulder", "elbow"]
    assert robot.usesPinocchioAlgorithms() == pinocchio_path
    ndof = robot.getNrOfDegreesOfFreedom()
    assert ndof == model.nv - (6 if floating else 0)
    # A multi-dof joint's positions have no limits; the velocity and torque limits stay.
    if len(names) > 1:
        assert np.all(np.isinf(robot.getJointPosMin()[:len(names)]))
    np.testing.assert_allclose(robot.getJointVelMax(), model.velocityLimit[model.nv - ndof:])

    rng = np.random.default_rng(3)
    for _ in range(5):
        joint_pos = rng.uniform(-1.5, 1.5, ndof)
        joint_vel = rng.normal(size=ndof)
        if floating:
            pose = pin.SE3(pin.exp3(rng.normal(size=3)), rng.normal(size=3))
            base_vel = rng.normal(size=6)
            robot.setRobotState(pose.homogeneous, joint_pos, base_vel, joint_vel, np.array([0.0, 0.0, -9.81]))
            # orca's base velocity is the base frame's twist in world axes; Pinocchio's the root's in its frame.
            v = np.concatenate([pose.rotation.T @ base_vel[:3], pose.rotation.T @ base_vel[3:], joint_vel])
            q = _pinocchio_configuration(model, joint_pos, pose)
        else:
            robot.setRobotState(joint_pos, joint_vel)
            v = joint_vel
            q = _pinocchio_configuration(model, joint_pos)
        assert robot.isStateValid(), robot.getStateError()
        _expect_same_as_pinocchio(robot, model, q, v, ["base", "upper", "lower"])


def test_joint_position_differences_are_pinocchios():
    """The posture task's error: to - from for one-dof joints, Pinocchio's difference
    (the relative motion's twist) for a planar and a free joint."""
    rng = np.random.default_rng(5)
    for kind in ("planar", "floating"):
        xml = _arm_on(kind)
        robot = orca.robot.RobotModel()
        robot.loadModelFromString(xml)
        model = pin.buildModelFromXML(xml)
        ndof = robot.getNrOfDegreesOfFreedom()
        for _ in range(5):
            a, b = rng.uniform(-2.0, 2.0, ndof), rng.uniform(-2.0, 2.0, ndof)
            expected = pin.difference(model, _pinocchio_configuration(model, a), _pinocchio_configuration(model, b))
            np.testing.assert_allclose(robot.getJointPosDifference(a, b), expected, atol=1e-12)
    with pytest.raises(RuntimeError, match="takes vectors of 8 joint positions, got 3"):
        robot.getJointPosDifference(np.zeros(3), np.zeros(8))


def _panda_coupling():
    """The Panda's mimic joint, and the matrix G (9 x 8) that maps the controller's
    velocities to those of the model that keeps the follower as a joint."""
    full = pin.buildModelFromUrdf(str(PANDA))
    G = np.zeros((full.nv, full.nv - 1))
    G[:8, :8] = np.eye(8)
    G[8, 7] = 1.0  # panda_finger_joint2 = 1 x panda_finger_joint1
    return full, G


def test_a_mimic_joint_follows_its_leader_and_is_not_a_dof():
    robot = orca.robot.RobotModel()
    robot.loadModelFromFile(str(PANDA))
    assert robot.getNrOfDegreesOfFreedom() == 8
    assert robot.getJointNames()[-1] == "panda_finger_joint1"
    (mimic,) = robot.getMimicJoints()
    assert (mimic.name, mimic.leader, mimic.multiplier, mimic.offset) == (
        "panda_finger_joint2", "panda_finger_joint1", 1.0, 0.0)
    assert not robot.usesPinocchioAlgorithms()  # orca's passes, the coupling folded in

    # Against the model whose follower is a joint of its own: the follower's
    # position and velocity from the leader's, M and the forces reduced by G.
    full, G = _panda_coupling()
    data = full.createData()
    rng = np.random.default_rng(7)
    for _ in range(5):
        q = rng.uniform(full.lowerPositionLimit[:8], full.upperPositionLimit[:8])
        v = rng.normal(size=8)
        robot.setRobotState(q, v)
        q_full, v_full = np.append(q, q[7]), G @ v
        M = pin.crba(full, data, q_full)
        M = np.triu(M) + np.triu(M, 1).T
        np.testing.assert_allclose(robot.getMassMatrix(), G.T @ M @ G, atol=1e-10)
        np.testing.assert_allclose(robot.getGeneralizedBiasForces(),
                                   G.T @ pin.nonLinearEffects(full, data, q_full, v_full), atol=1e-10)
        pin.forwardKinematics(full, data, q_full, v_full, np.zeros(9))
        pin.computeJointJacobians(full, data, q_full)
        pin.updateFramePlacements(full, data)
        for frame in ("panda_rightfinger", "panda_leftfinger", "panda_hand"):
            fid = full.getFrameId(frame)
            np.testing.assert_allclose(robot.getTransform(frame), data.oMf[fid].homogeneous, atol=1e-12)
            np.testing.assert_allclose(robot.getFrameFreeFloatingJacobian(frame),
                                       pin.getFrameJacobian(full, data, fid, pin.LOCAL_WORLD_ALIGNED) @ G, atol=1e-10)
            np.testing.assert_allclose(
                robot.getFrameBiasAcc(frame),
                pin.getFrameClassicalAcceleration(full, data, fid, pin.LOCAL_WORLD_ALIGNED).vector, atol=1e-10)
    # And every quantity against Pinocchio's own mimic algorithms.
    model = pin.buildModelFromUrdf(str(PANDA), mimic=True)
    _expect_same_as_pinocchio(robot, model, q, v, ["panda_rightfinger", "panda_leftfinger", "panda_hand"])


def test_followers_in_any_order_and_in_chains_with_multipliers_and_offsets():
    """A follower parsed before its leader (which Pinocchio's own mimic joints
    refuse), and a follower of that follower: q_a = -0.5 q_elbow + 0.2 and
    q_b = 2 q_a - 0.1 = -q_elbow + 0.3, against the model with every joint free."""
    xml = _arm_on("revolute").replace("</robot>", f"""
  {_link("tip_a", 0.3, (0.05, 0.0, 0.0))}
  {_link("tip_b", 0.2, (0.0, 0.05, 0.0))}
  <joint name="a_follower" type="revolute"><parent link="upper"/><child link="tip_a"/>
    <origin xyz="0 0.1 0.2"/><axis xyz="1 0 0"/><limit effort="5" velocity="3" lower="-3" upper="3"/>
    <mimic joint="elbow" multiplier="-0.5" offset="0.2"/></joint>
  <joint name="b_follower" type="prismatic"><parent link="tip_a"/><child link="tip_b"/>
    <origin xyz="0.1 0 0"/><axis xyz="0 0 1"/><limit effort="5" velocity="3" lower="-3" upper="3"/>
    <mimic joint="a_follower" multiplier="2" offset="-0.1"/></joint>
</robot>""")
    robot = orca.robot.RobotModel()
    robot.loadModelFromString(xml)
    assert robot.getJointNames() == ["root", "shoulder", "elbow"]
    assert [(m.name, m.leader, m.multiplier, m.offset) for m in robot.getMimicJoints()] == [
        ("a_follower", "elbow", -0.5, 0.2), ("b_follower", "elbow", -1.0, pytest.approx(0.3))]
    with pytest.raises(ValueError):
        pin.buildModelFromXML(xml, mimic=True)  # Pinocchio wants each leader first
    full = pin.buildModelFromXML(xml)
    data = full.createData()
    order = [full.names[j] for j in range(1, full.njoints)]
    assert order.index("a_follower") < order.index("elbow")
    G = np.zeros((full.nv, 3))
    offsets = np.zeros(full.nv)
    for name, dof, multiplier, offset in [("root", 0, 1, 0), ("shoulder", 1, 1, 0), ("elbow", 2, 1, 0),
                                          ("a_follower", 2, -0.5, 0.2), ("b_follower", 2, -1.0, 0.3)]:
        column = full.joints[full.getJointId(name)].idx_v
        G[column, dof], offsets[column] = multiplier, offset
    rng = np.random.default_rng(13)
    for _ in range(5):
        q, v, dv = rng.uniform(-1, 1, 3), rng.normal(size=3), rng.normal(size=3)
        robot.setRobotState(q, v)
        q_full = G @ q + offsets
        M = pin.crba(full, data, q_full)
        M = np.triu(M) + np.triu(M, 1).T
        np.testing.assert_allclose(robot.getMassMatrix(), G.T @ M @ G, atol=1e-10)
        np.testing.assert_allclose(robot.getGeneralizedBiasForces(),
                                   G.T @ pin.nonLinearEffects(full, data, q_full, G @ v), atol=1e-10)
        np.testing.assert_allclose(robot.getGeneralizedGravityTorques(),
                                   G.T @ pin.computeGeneralizedGravity(full, data, q_full), atol=1e-10)
        pin.ccrba(full, data, q_full, G @ v)
        np.testing.assert_allclose(robot.getCentroidalMomentumMatrix(), data.Ag @ G, atol=1e-10)
        pin.forwardKinematics(full, data, q_full, G @ v, np.zeros(full.nv))
        pin.computeJointJacobians(full, data, q_full)
        pin.updateFramePlacements(full, data)
        for frame in ("tip_a", "tip_b", "lower"):
            fid = full.getFrameId(frame)
            np.testing.assert_allclose(robot.getTransform(frame), data.oMf[fid].homogeneous, atol=1e-12)
            J = pin.getFrameJacobian(full, data, fid, pin.LOCAL_WORLD_ALIGNED)
            np.testing.assert_allclose(robot.getFrameFreeFloatingJacobian(frame), J @ G, atol=1e-10)
            np.testing.assert_allclose(
                robot.getFrameBiasAcc(frame),
                pin.getFrameClassicalAcceleration(full, data, fid, pin.LOCAL_WORLD_ALIGNED).vector, atol=1e-10)
        # The follower's acceleration is the multiplier's share of the leader's.
        a_full = pin.rnea(full, data, q_full, G @ v, G @ dv)
        np.testing.assert_allclose(robot.getMassMatrix() @ dv + robot.getGeneralizedBiasForces(), G.T @ a_full,
                                   atol=1e-9)


def test_a_mimic_tag_without_a_moving_leader_is_said_and_left_out():
    xml = _arm_on("revolute").replace('<axis xyz="0.6 0 0.8"/>', '<axis xyz="0.6 0 0.8"/><mimic joint="wrist"/>')
    robot = orca.robot.RobotModel()
    robot.loadModelFromString(xml)
    assert robot.getJointNames() == ["root", "shoulder", "elbow"] and not robot.getMimicJoints()
    assert robot.getLoadWarnings() == [
        "joint 'elbow': <mimic joint=\"wrist\"/> names no other moving one-dof joint; read as a joint of its own"]


def _finger_posture(robot, finger_target):
    """The Panda's controller of the issue's test: the hand held, the posture
    moving the fingers (both, through the leader) to `finger_target`."""
    controller = orca.optim.Controller("fingers", robot)
    posture = orca.task.JointAccelerationTask("posture")
    posture.pid().setProportionalGain(100.0)
    posture.pid().setDerivativeGain(20.0)
    controller.addTask(posture)
    q_des = robot.getJointPos().copy()
    q_des[-1] = finger_target
    posture.setDesired(q_des, np.zeros(8), np.zeros(8))
    controller.addConstraint(orca.constraint.JointTorqueLimitConstraint("torque_limits"))
    controller.activateTasksAndConstraints()
    return controller


def test_the_controllers_torques_move_the_follower_with_its_leader():
    """The solution's torque is the inverse dynamics of the model whose follower
    is a joint of its own, moved at multiplier x the leader's acceleration:
    tau = G' (M G dq + C + G) (the leader's motor drives both fingers)."""
    full, G = _panda_coupling()
    data = full.createData()
    rng = np.random.default_rng(11)
    robot = orca.robot.RobotModel()
    robot.loadModelFromFile(str(PANDA))
    q = rng.uniform(full.lowerPositionLimit[:8], full.upperPositionLimit[:8])
    v = rng.normal(size=8)
    robot.setRobotState(q, v)
    controller = _finger_posture(robot, 0.035)
    for k in range(3):
        assert controller.update(k * 1e-3, 1e-3), controller.getReturnCode()
        dv = controller.getJointAccelerationCommand()
        tau = controller.getJointTorqueCommand()
        expected = G.T @ pin.rnea(full, data, np.append(q, q[7]), G @ v, G @ dv)
        np.testing.assert_allclose(tau, expected, atol=1e-8 * (1 + np.abs(expected).max()))
        assert abs(dv[7]) > 0.1  # the fingers do move


def test_in_mujoco_the_follower_finger_moves_as_its_leader():
    """Closed loop: the controller opens the fingers from 1 to 3.5 cm; MuJoCo keeps
    its own coupling (a joint equality), the follower's acceleration is the
    leader's at every cycle, and the fingers reach their target."""
    from orca.mujoco_bridge import MujocoSimulation

    robot = orca.robot.RobotModel()
    robot.loadModelFromFile(str(PANDA))
    sim = MujocoSimulation(str(PANDA), robot.getJointNames(), floor=False)
    home = np.array([0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785, 0.01])
    sim.set_state(home)
    sim.send_state_to(robot)
    controller = _finger_posture(robot, 0.035)
    leader, follower = (sim.model.joint(f"panda_finger_joint{k}").dofadr[0] for k in (1, 2))
    worst, largest = 0.0, 0.0
    for k in range(1000):
        sim.send_state_to(robot)
        assert controller.update(k * 1e-3, 1e-3), controller.getReturnCode()
        sim.step(controller.getJointTorqueCommand(), 1e-3)
        worst = max(worst, abs(sim.data.qacc[follower] - sim.data.qacc[leader]))
        largest = max(largest, abs(sim.data.qacc[leader]))
    q, _ = sim.joint_state()
    print(f"finger accelerations up to {largest:.2f} m/s^2, follower - leader at most {worst:.2e}; "
          f"fingers at {1e3 * q[-1]:.2f} mm (target 35 mm)")
    assert largest > 0.5
    assert worst < 1e-3 * largest
    assert abs(q[-1] - 0.035) < 5e-4
    follower_q = sim.data.qpos[sim.model.joint("panda_finger_joint2").qposadr[0]]
    assert abs(follower_q - q[-1]) < 1e-5
