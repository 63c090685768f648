"""A Go1 on four ball feet in MuJoCo: the trunk through roll, pitch, yaw and
height, then pushed from the side and from the front (examples/go1_stand.yaml)."""

from pathlib import Path

import numpy as np
import pytest

from orca.scenario import Scenario

EXAMPLES = Path(__file__).resolve().parents[2] / "examples"


@pytest.fixture(scope="module")
def stand():
    scenario = Scenario.from_file(EXAMPLES / "go1_stand.yaml")
    return scenario, scenario.run()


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
