"""A Go1 on its ball feet in MuJoCo: the trunk through roll, pitch, yaw and
height, then pushed (go1_stand); each foot lifted over the triangle of the
others (go1_three_legs); a static crawl of twelve steps (go1_crawl)."""

from pathlib import Path

import numpy as np
import pytest

from orca.scenario import Scenario

EXAMPLES = Path(__file__).resolve().parents[2] / "examples"


def _run(name, tmp_path=None, drives=None):
    """The scenario examples/NAME.yaml and what its run recorded; with `drives`
    (controller keys), commanded through those drives, simulated at 4 kHz."""
    path = EXAMPLES / f"{name}.yaml"
    if drives is not None:
        text = path.read_text().replace("  qp_solver: eiquadprog\n", "  qp_solver: eiquadprog\n" + drives, 1)
        text = text.replace("\nscenario:\n", "\nscenario:\n  simulation_timestep: 0.00025\n  drive_rate: 4000\n", 1)
        path = tmp_path / f"{name}_drives.yaml"
        path.write_text(text)
    scenario = Scenario.from_file(path)
    return scenario, scenario.run()


# Unitree's motor drivers run a joint impedance law at a higher rate than the
# controller: kp 20 N.m/rad and kd 0.5 N.m.s/rad, the gains of its examples.
IMPEDANCE = "  command_mode: joint_impedance\n  drive_stiffness: 20\n  drive_damping: 0.5\n"


@pytest.fixture(scope="module", params=["torque", "joint_impedance"])
def stand(request, tmp_path_factory):
    """go1_stand as it is (torque), and through 4 kHz joint impedance drives: the same figures hold."""
    if request.param == "torque":
        return _run("go1_stand")
    return _run("go1_stand", tmp_path_factory.mktemp("drives"), IMPEDANCE)


def test_go1_stand_moves_its_trunk_through_every_reference_within_bounds(stand):
    scenario, result = stand
    metrics = result.metrics()
    assert metrics["solve_failures"] == 0
    trunk = metrics["tracking"]["trunk"]
    # Outside the pushes (and the second after each): within 1 cm and 0.02 rad of the reference.
    assert trunk["position_error_max_outside_pushes"] < 0.01
    assert trunk["orientation_error_max_outside_pushes"] < 0.02
    # The references asked at least 0.2 rad of roll, pitch and yaw each and 5 cm of height,
    # and each was reached.
    waypoints = scenario.trajectories[0].waypoints
    turns = [np.arccos(np.clip((np.trace(w.target[:3, :3]) - 1.0) / 2.0, -1.0, 1.0)) for w in waypoints]
    axes = [np.argmax(np.abs([w.target[2, 1] - w.target[1, 2], w.target[0, 2] - w.target[2, 0],
                              w.target[1, 0] - w.target[0, 1]])) for w in waypoints]
    for axis in range(3):
        assert max(t for t, a in zip(turns, axes) if a == axis) >= 0.2
    assert max(w.target[2, 3] for w in waypoints) >= 0.05
    for reached in metrics["waypoints"]:
        assert reached["position_error"] < 5e-3 and reached["orientation_error"] < 0.01, reached
    # Within every limit.
    assert np.all(np.abs(result.torque) <= result.torque_limit + 1e-9)
    assert metrics["max_joint_position_limit_violation"] < 1e-4


def test_go1_stand_keeps_its_feet_and_survives_the_pushes(stand):
    scenario, result = stand
    metrics = result.metrics()
    # The feet do not slip: each held point within 2 mm of where its contact was made.
    for foot, drift in metrics["contact_drift_max"].items():
        assert drift < 2e-3, (foot, drift)
    # A lateral and a frontal push, each of 0.3 m/s times the robot's mass.
    pushes = metrics["pushes"]
    assert len(pushes) == 2
    assert abs(pushes[0]["force"][1]) > 0 and abs(pushes[1]["force"][0]) > 0
    assert all(push["velocity_change"] >= 0.3 - 1e-9 for push in pushes)
    # Felt, and recovered from: the trunk moved, then came back to its reference.
    during = ~result.outside_pushes()
    assert np.max(result.position_error[during, 0]) > 1.5 * metrics["tracking"]["trunk"][
        "position_error_max_outside_pushes"]
    assert metrics["tracking"]["trunk"]["position_error_final"] < 1e-3


@pytest.fixture(scope="module")
def three_legs():
    return _run("go1_three_legs")


def _inside_triangle(point, corners, margin):
    """True if point is inside the triangle, at least margin from each edge."""
    for i in range(3):
        a, b, c = corners[i], corners[(i + 1) % 3], corners[(i + 2) % 3]
        edge = b - a
        normal = np.array([-edge[1], edge[0]]) / np.linalg.norm(edge)
        if np.dot(c - a, normal) < 0:
            normal = -normal
        if np.dot(point - a, normal) < margin:
            return False
    return True


def test_go1_three_legs_lifts_each_foot_over_a_support_triangle(three_legs):
    scenario, result = three_legs
    metrics = result.metrics()
    assert metrics["solve_failures"] == 0
    # Each foot released, lifted by 5 cm, put back and its contact made again, in turn.
    switches = metrics["contact_switches"]
    assert [(s["contact"], s["activate"]) for s in switches] == [
        (f"{foot}_foot", made) for foot in ("FL", "FR", "RL", "RR") for made in (False, True)]
    assert all(s["max_torque_step"] < 5.0 for s in switches)
    swings = [w for w in metrics["waypoints"] if w["task"].endswith("_swing")]
    assert len(swings) == 8 and all(w["position_error"] < 3e-3 for w in swings), swings
    lifts = [w for w in scenario.trajectories if w.task.endswith("_swing")]
    assert all(t.waypoints[0].target[2, 3] >= 0.05 for t in lifts)
    # Before each lift the CoM's reference is inside the triangle of the three other
    # feet, 5 cm from its edges, and the CoM reaches it.
    com = scenario.trajectories[0]
    start = result.com_position[int(np.searchsorted(result.time, com.start))]
    names = result.contact_names
    for index, foot in enumerate(("FL", "FR", "RL", "RR")):
        lifted_at = next(s["time"] for s in switches if s["contact"] == f"{foot}_foot" and not s["activate"])
        k = int(np.searchsorted(result.time, lifted_at))
        corners = [result.contact_position[k, i, :2] for i, name in enumerate(names) if name != f"{foot}_foot"]
        target = start[:2] + com.waypoints[index].target[:2]
        assert _inside_triangle(target, corners, 0.05), (foot, target, corners)
    assert all(w["position_error"] < 5e-3 for w in metrics["waypoints"] if w["task"] == "com")
    # The feet on the ground do not slip; the trunk stays level at its height.
    for foot, drift in metrics["contact_drift_max"].items():
        assert drift < 2e-3, (foot, drift)
    assert metrics["tracking"]["trunk"]["position_error_max"] < 0.01
    assert metrics["tracking"]["trunk"]["orientation_error_max"] < 0.02
    assert np.all(np.abs(result.torque) <= result.torque_limit + 1e-9)
    assert metrics["max_joint_position_limit_violation"] < 1e-4


@pytest.fixture(scope="module")
def crawl():
    return _run("go1_crawl")


def test_go1_crawl_walks_27_cm_in_twelve_steps_without_slipping(crawl):
    scenario, result = crawl
    metrics = result.metrics()
    assert metrics["solve_failures"] == 0
    # Twelve steps, three of each foot, each a release then a contact made again.
    switches = metrics["contact_switches"]
    releases = [s["contact"] for s in switches if not s["activate"]]
    assert len(releases) == 12 and all(releases.count(f"{foot}_foot") == 3 for foot in ("FL", "FR", "RL", "RR"))
    assert len(switches) == 24 and all(s["max_torque_step"] < 5.0 for s in switches)
    # Each swing an arc 5 cm high, landing 9 cm ahead within 3 mm of its reference.
    for swing in (t for t in scenario.trajectories if t.task.endswith("_swing")):
        apexes, landings = swing.waypoints[0::2], swing.waypoints[1::2]
        assert all(w.target[2, 3] >= 0.05 for w in apexes)
        assert [round(w.target[0, 3], 3) for w in landings] == [0.09, 0.18, 0.27]
    # (At touch-down: after it the ball rolls with the leg, carrying its centre.)
    for switch in (s for s in switches if s["activate"]):
        k = int(np.searchsorted(result.time, switch["time"]))
        task = result.task_names.index(switch["contact"].replace("_foot", "_swing"))
        assert result.position_error[k, task] < 3e-3, switch
    # Before each lift, the CoM's reference inside the triangle of the three other feet.
    com = scenario.trajectories[0]
    start = result.com_position[int(np.searchsorted(result.time, com.start))]
    for step, switch in enumerate(s for s in switches if not s["activate"]):
        k = int(np.searchsorted(result.time, switch["time"]))
        corners = [result.contact_position[k, i, :2] for i, name in enumerate(result.contact_names)
                   if name != switch["contact"]]
        assert _inside_triangle(start[:2] + com.waypoints[step].target[:2], corners, 0.04), step
    # The trunk went at least 25 cm forward, level, at its height, and never fell.
    assert scenario.robot.getTransform("trunk")[0, 3] >= 0.25
    assert metrics["tracking"]["trunk"]["position_error_max"] < 0.01
    assert metrics["tracking"]["trunk"]["orientation_error_max"] < 0.02
    assert metrics["min_com_height"] > result.com_position[0, 2] - 0.05
    for foot, drift in metrics["contact_drift_max"].items():
        assert drift < 2e-3, (foot, drift)
    assert np.all(np.abs(result.torque) <= result.torque_limit + 1e-9)
    assert metrics["max_joint_position_limit_violation"] < 1e-4
