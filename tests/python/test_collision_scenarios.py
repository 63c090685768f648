"""The collision constraints in closed loop in MuJoCo: the Panda's hand sent
behind a box and Talos's hands sent across its torso, with MuJoCo's own
contacts and distances as the judge; the same scenarios without the
constraints show the crossing. Also their Python API, the video's closest
pairs and the live view's obstacles."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import orca
from orca.scenario import Scenario

EXAMPLES = Path(__file__).resolve().parents[2] / "examples"
# MuJoCo's distance may fall below the margin by the motion of one cycle and
# the difference between its hulls and Coal's.
TOLERANCE = 2e-3


def run(name, without=()):
    scenario = Scenario.from_file(EXAMPLES / name)
    scenario.remove_constraints(without)
    return scenario, scenario.run()


@pytest.fixture(scope="module")
def panda():
    return run("panda_obstacle.yaml")


@pytest.fixture(scope="module")
def talos():
    return run("talos_self_collision.yaml")


def _within_limits(result):
    assert np.all(np.abs(result.torque) <= result.torque_limit + 1e-9)
    assert result.metrics()["max_joint_position_limit_violation"] < 1e-4


def _report(name, collision):
    print(f"{name}: smallest distance in MuJoCo {1e3 * collision['min_distance']:.1f} mm, "
          f"{collision['contact_cycles']} cycles with a contact, the first {collision['first_contacts'][:2]}")


def _kept_at_the_margin(scenario, result, constraint):
    """No failed cycle, no contact in MuJoCo, MuJoCo's smallest distance at the
    constraint's margin (not below it, and reached: the constraint acted),
    the limits kept."""
    collision = result.metrics()["collision"]
    _report(scenario.controller.getName(), collision)
    assert result.metrics()["solve_failures"] == 0
    assert collision["contact_cycles"] == 0, collision["first_contacts"]
    margin = scenario.controller.getConstraint(constraint).getMinimumDistance()
    assert collision["minimum_distance_set"] == margin
    assert margin - TOLERANCE <= collision["min_distance"] < margin + 5e-3
    _within_limits(result)


def _crossing(name, without):
    """The scenario without the constraint: its first contacts' bodies."""
    scenario, result = run(name, without=[without])
    collision = result.metrics()["collision"]
    _report(f"{name} without {without}", collision)
    assert result.metrics()["solve_failures"] == 0
    assert collision["contact_cycles"] > 100
    assert collision["minimum_distance_set"] is None  # no constraint left
    return {geom.split("/")[0] for c in collision["first_contacts"] for geom in c["geoms"]}


def test_panda_keeps_off_the_box_it_reaches_behind(panda):
    scenario, result = panda
    _kept_at_the_margin(scenario, result, "box_avoidance")
    # The box was in the way: the hand stayed short of the target behind it.
    assert result.metrics()["waypoints"][0]["position_error"] > 0.1


def test_panda_without_the_constraint_goes_into_the_box():
    assert "obstacle" in _crossing("panda_obstacle.yaml", "box_avoidance")


def test_talos_keeps_its_arms_off_its_body(talos):
    scenario, result = talos
    _kept_at_the_margin(scenario, result, "self_collision")
    assert result.metrics()["min_com_height"] > 0.87


def test_talos_without_the_constraint_crosses_its_torso():
    bodies = _crossing("talos_self_collision.yaml", "self_collision")
    assert any(b.startswith("arm_") for b in bodies) and bodies & {"base_link", "torso_1_link", "torso_2_link"}


def test_the_cli_runs_a_scenario_without_a_constraint_and_plots_the_distances(tmp_path):
    done = subprocess.run([sys.executable, "-m", "orca", "sim", str(EXAMPLES / "panda_obstacle.yaml"), "--no-progress",
                           "--out", str(tmp_path), "--without", "box_avoidance"], capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    assert "without box_avoidance" in done.stdout
    assert "cycles with a contact" in done.stdout and "contact obstacle/box" in done.stdout
    assert (tmp_path / "collisions.png").stat().st_size > 10000
    bad = subprocess.run([sys.executable, "-m", "orca", "sim", str(EXAMPLES / "panda_obstacle.yaml"), "--no-progress",
                          "--without", "no_such_constraint"], capture_output=True, text=True)
    assert bad.returncode != 0 and "no_such_constraint" in bad.stderr


def test_obstacles_and_closest_pairs_from_python():
    robot = orca.robot.RobotModel()
    robot.loadModelFromFile("package://example-robot-data/robots/panda_description/urdf/panda.urdf")
    home = np.array([0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785, 0.02])
    robot.setRobotState(home, np.zeros(8))
    controller = orca.optim.Controller("c", robot)
    avoid = orca.constraint.ObstacleAvoidanceConstraint("avoid")
    controller.addConstraint(avoid)
    avoid.setLinks(["panda_hand", "panda_link[67]"])
    ball = orca.constraint.Obstacle()
    ball.name = "ball"
    ball.shape = orca.constraint.obstacleShapeFromString("sphere")
    ball.size = np.array([0.05])
    hand = np.asarray(robot.getTransform("panda_hand"))[:3, 3]
    ball.pose = np.eye(4)
    ball.pose[:3, 3] = hand + [0.0, 0.0, -0.15]
    avoid.addObstacle(ball)
    with pytest.raises(RuntimeError, match="no link"):
        avoid.setLinks(["elbow_*"])
    assert avoid.getNumberOfPairs() == 3  # hand, link6, link7 (link8 has no geometry)
    controller.activateTasksAndConstraints()
    assert controller.update(0.0, 0.001)
    pairs = avoid.getBoundedPairs()
    assert len(pairs) >= 1 and avoid.getShapeName(pairs[0].second) == "ball"
    closest = pairs[0]
    # The witness points are on the ball's surface and the normal joins them.
    assert np.linalg.norm(np.asarray(closest.second_point) - ball.pose[:3, 3]) == pytest.approx(0.05, abs=1e-9)
    gap = np.asarray(closest.second_point) - np.asarray(closest.first_point)
    assert np.allclose(gap / np.linalg.norm(gap), closest.normal)
    assert closest.distance == pytest.approx(np.linalg.norm(gap), abs=1e-12)
    self_collision = orca.constraint.SelfCollisionConstraint("self")
    controller.addConstraint(self_collision)
    every = self_collision.getNumberOfPairs()
    self_collision.setLinks(["panda_hand"])
    assert 0 < self_collision.getNumberOfPairs() < every
    assert all("panda_hand" in pair for pair in self_collision.getLinkPairs())


def test_the_video_draws_the_closest_pairs():
    from orca.mujoco_bridge import MujocoSimulation
    from orca.video import VideoRecorder

    scenario = Scenario.from_file(EXAMPLES / "panda_obstacle.yaml")
    robot = scenario.robot
    sim = MujocoSimulation(robot.getUrdfUrl(), robot.getJointNames(), obstacles=scenario.obstacles)
    sim.set_state(scenario.initial_posture)
    recorder = VideoRecorder("unused.gif", width=320, height=240)
    recorder(sim)
    # A segment from the hand to the box, as the scenario sets it each cycle.
    hand = sim.data.body("panda_hand").xpos.copy()
    sim.overlay_segments = [(hand, np.array([0.5, 0.0, 0.45]))]
    recorder(sim)
    plain, drawn = recorder.frames
    changed = np.any(drawn != plain, axis=2)
    assert np.count_nonzero(changed) > 50
    # In red.
    assert np.all(drawn[changed][:, 0] >= drawn[changed][:, 1])
    recorder._renderer.close()


def test_the_viewer_shows_the_obstacles_and_the_closest_pairs():
    pytest.importorskip("viser")
    from orca.viewer import Viewer

    scenario = Scenario.from_file(EXAMPLES / "panda_obstacle.yaml")
    controller = scenario.controller
    constraint = controller.getConstraint("box_avoidance")
    # Near the box: the hand over its top edge.
    robot = scenario.robot
    posture = np.array([0.0, 0.3, 0.0, -1.6, 0.0, 1.9, 0.785, 0.02])
    robot.setRobotState(posture, np.zeros(8))
    controller.activateTasksAndConstraints()
    controller.update(0.0, 0.001)
    viewer = Viewer(controller, port=8093)
    try:
        viewer.draw(0.0)
        points = np.asarray(viewer._closest.points)
        bounded = constraint.getBoundedPairs()
        assert len(bounded) > 0, constraint.getSmallestDistance()
        assert points.shape == (len(bounded), 2, 3)
        assert np.allclose(points[0, 0], bounded[0].first_point)
        assert "/obstacles/box" in {node for node in viewer.server.scene._handle_from_node_name}
    finally:
        viewer.close()
