"""The MuJoCo bridge against MuJoCo's own kinematics and dynamics."""

import numpy as np
import pytest
from PIL import Image

import orca  # before mujoco: it picks MuJoCo's offscreen GL backend

import mujoco  # noqa: E402
from orca.mujoco_bridge import MujocoSimulation
from orca.video import VideoRecorder

PANDA = "package://example-robot-data/robots/panda_description/urdf/panda.urdf"
TALOS = "package://example-robot-data/robots/talos_data/robots/talos_reduced.urdf"


def random_rotation(rng):
    q = rng.normal(size=4)
    q /= np.linalg.norm(q)
    matrix = np.zeros(9)
    mujoco.mju_quat2Mat(matrix, q)
    return matrix.reshape(3, 3)


def load(url, base):
    robot = orca.robot.RobotModel()
    robot.loadModelFromFile(url, base)
    sim = MujocoSimulation(url, robot.getJointNames(), floating_base=base == orca.robot.BaseType.Floating)
    return robot, sim


def test_floating_base_state_matches_mujoco_kinematics():
    """MuJoCo's free joint has a world-axes linear and a body-axes angular
    velocity; the bridge converts it, so frame velocities must agree."""
    robot, sim = load(TALOS, orca.robot.BaseType.Floating)
    rng = np.random.default_rng(0)
    n = robot.getNrOfDegreesOfFreedom()
    for _ in range(3):
        pose = np.eye(4)
        pose[:3, :3] = random_rotation(rng)
        pose[:3, 3] = rng.uniform(-1, 1, 3)
        sim.set_state(rng.uniform(-0.3, 0.3, n), rng.uniform(-1, 1, n), pose)
        sim.data.qvel[0:6] = rng.uniform(-1, 1, 6)
        mujoco.mj_forward(sim.model, sim.data)
        sim.send_state_to(robot)
        for body in ("arm_left_7_link", "leg_right_6_link", "torso_2_link", "head_2_link"):
            b = sim.model.body(body).id
            np.testing.assert_allclose(robot.getTransform(body)[:3, 3], sim.data.xpos[b], atol=1e-12)
            np.testing.assert_allclose(robot.getTransform(body)[:3, :3], sim.data.xmat[b].reshape(3, 3), atol=1e-12)
            # MuJoCo reports [angular; linear] at the body's centre of mass, world axes.
            velocity = np.zeros(6)
            mujoco.mj_objectVelocity(sim.model, sim.data, mujoco.mjtObj.mjOBJ_BODY, b, velocity, 0)
            twist = robot.getFrameVelocity(body)
            at_com = twist[:3] + np.cross(twist[3:], sim.data.xipos[b] - sim.data.xpos[b])
            np.testing.assert_allclose(twist[3:], velocity[:3], atol=1e-12)
            np.testing.assert_allclose(at_com, velocity[3:], atol=1e-12)


def coupling(robot, sim):
    """G (MuJoCo's nv x the controller's nv): MuJoCo's velocities from the
    controller's, a mimic joint's being its multiplier times its leader's."""
    G = np.zeros((sim.model.nv, robot.getNrOfDegreesOfFreedom()))
    for i, name in enumerate(robot.getJointNames()):
        G[sim.model.joint(name).dofadr[0], i] = 1.0
    for mimic in robot.getMimicJoints():
        G[sim.model.joint(mimic.name).dofadr[0], robot.getJointNames().index(mimic.leader)] = mimic.multiplier
    return G


def test_fixed_base_dynamics_match_mujoco():
    """MuJoCo keeps the Panda's second finger as a joint of its own, tied to
    the first by an equality: its M and forces, reduced by the coupling, are
    the controller's."""
    robot, sim = load(PANDA, orca.robot.BaseType.Fixed)
    rng = np.random.default_rng(1)
    n = robot.getNrOfDegreesOfFreedom()
    sim.set_state(rng.uniform(robot.getJointPosMin(), robot.getJointPosMax()), rng.uniform(-1, 1, n))
    sim.send_state_to(robot)
    G = coupling(robot, sim)
    assert sim.model.nv == n + 1
    finger1, finger2 = (sim.model.joint(f"panda_finger_joint{k}").qposadr[0] for k in (1, 2))
    assert sim.data.qpos[finger2] == sim.data.qpos[finger1]  # the bridge placed the follower
    M = np.zeros((sim.model.nv, sim.model.nv))
    mujoco.mj_fullM(sim.model, sim.data, M)
    np.testing.assert_allclose(robot.getMassMatrix(), G.T @ M @ G, atol=1e-10)
    np.testing.assert_allclose(robot.getGeneralizedBiasForces(), G.T @ sim.data.qfrc_bias, atol=1e-9)


def test_torques_are_applied_as_commanded_and_the_mimic_joint_follows():
    """tau = M a + h accelerates the Panda by a; MuJoCo's equality drives the
    follower finger with the leader's acceleration (ratio 1)."""
    robot, sim = load(PANDA, orca.robot.BaseType.Fixed)
    n = robot.getNrOfDegreesOfFreedom()
    sim.set_state(np.array([0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785, 0.02]))
    sim.send_state_to(robot)
    a = np.linspace(-1.0, 1.0, n)
    sim.data.ctrl[:] = robot.getMassMatrix() @ a + robot.getGeneralizedBiasForces()
    mujoco.mj_forward(sim.model, sim.data)
    # (MuJoCo's equality is a stiff constraint, not a rigid one: 6e-5 rad/s^2 apart.)
    np.testing.assert_allclose(sim.data.qacc, coupling(robot, sim) @ a, atol=2e-4)


@pytest.mark.parametrize("suffix", [".gif", ".mp4"])
def test_video_files_are_written(tmp_path, suffix):
    robot, sim = load(PANDA, orca.robot.BaseType.Fixed)
    sim.set_state(np.array([0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785, 0.02]))
    recorder = VideoRecorder(tmp_path / f"clip{suffix}", width=160, height=120)
    for k in range(10):
        sim.step(robot.getGeneralizedGravityTorques() * 0.0, 0.01)
        recorder(sim)
    path = recorder.finish()
    assert path.stat().st_size > 1000
    if suffix == ".gif":
        with Image.open(path) as gif:
            assert gif.size == (160, 120)
    else:
        import imageio.v3 as iio

        frames = iio.imread(path)
        assert frames.shape[0] == 10 and frames.std() > 5.0
