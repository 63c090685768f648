"""Talos walking in MuJoCo through the scenario's walk key: no fall, no failed
cycle, each foot landed where planned, the distance reached, the limits
kept, and the torque's change per cycle at each contact switch small."""

from pathlib import Path

import numpy as np
import pytest

from orca.scenario import Scenario

EXAMPLES = Path(__file__).resolve().parents[2] / "examples"


@pytest.fixture(scope="module")
def walk():
    scenario = Scenario.from_file(EXAMPLES / "talos_walk.yaml")
    return scenario, scenario.run()


def test_talos_walks_ten_steps_and_stops_with_its_feet_level(walk):
    scenario, result = walk
    metrics = result.metrics()
    w = metrics["walk"]
    print(f"talos_walk: {w['distance']:.3f} m of {w['planned_distance']:.3f} m, landings within "
          f"{1e3 * w['max_landing_position_error']:.1f} mm / {w['max_landing_yaw_error']:.4f} rad, base down at most "
          f"{1e3 * w['base_height_drop_max']:.1f} mm, controller {metrics['controller_time_us']['median']:.0f} us")
    assert metrics["solve_failures"] == 0
    assert w["base_height_drop_max"] < 0.15
    assert len(w["landings"]) == 10
    assert w["max_landing_position_error"] < 0.02 and w["max_landing_yaw_error"] < 0.05
    assert w["planned_distance"] == pytest.approx(1.35)
    assert w["distance"] == pytest.approx(w["planned_distance"], rel=0.05)
    assert abs(w["turn"] - w["planned_turn"]) < 0.1
    assert np.all(np.abs(result.torque) <= result.torque_limit + 1e-9)
    assert metrics["max_joint_position_limit_violation"] < 1e-4
    switches = metrics["contact_switches"]
    assert len(switches) == 20  # each foot released and made once per step
    assert max(s["max_torque_step"] for s in switches) < 10.0, switches
