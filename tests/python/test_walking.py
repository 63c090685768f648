"""Talos walking in MuJoCo through the scenario's walk key: straight, turning
90 degrees, and pushed mid-walk. Each: no fall (the base never more than
15 cm below its start), no failed cycle, each foot landed within 2 cm and
0.05 rad of its footstep, the distance and the heading reached (5 %, 0.1
rad), the limits kept, and the torque's change per cycle around each
contact switch under 10 N.m."""

from pathlib import Path

import numpy as np
import pytest

from orca.scenario import Scenario

EXAMPLES = Path(__file__).resolve().parents[2] / "examples"


_RUNS = {}


def _run(name):
    if name not in _RUNS:
        _RUNS[name] = Scenario.from_file(EXAMPLES / f"{name}.yaml").run()
    return _RUNS[name]


@pytest.mark.parametrize("name, steps, distance, turn", [
    ("talos_walk", 10, 1.35, 0.0),
    ("talos_walk_turn", 8, None, np.pi / 2),
    ("talos_walk_push", 10, 1.35, 0.0),
    ("talos_walk_replan", 3 + 6, None, np.pi / 2),
])
def test_talos_walks_and_stops_with_its_feet_level(name, steps, distance, turn):
    result = _run(name)
    metrics = result.metrics()
    w = metrics["walk"]
    switches = metrics["contact_switches"]
    largest_switch_step = max(s["max_torque_step"] for s in switches)
    print(f"{name}: {w['distance']:.3f} m of {w['planned_distance']:.3f} m, turned {w['turn']:.4f} of "
          f"{w['planned_turn']:.4f} rad, landings within {1e3 * w['max_landing_position_error']:.1f} mm / "
          f"{w['max_landing_yaw_error']:.4f} rad, base down at most {1e3 * w['base_height_drop_max']:.1f} mm, "
          f"torque step at a switch at most {largest_switch_step:.2f} N.m, controller "
          f"{metrics['controller_time_us']['median']:.0f} us median, {metrics['controller_time_us']['p99']:.0f} us p99")
    assert metrics["solve_failures"] == 0
    assert w["base_height_drop_max"] < 0.15
    assert len(w["landings"]) == steps
    assert w["max_landing_position_error"] < 0.02 and w["max_landing_yaw_error"] < 0.05
    if distance is not None:
        assert w["planned_distance"] == pytest.approx(distance)
    assert w["distance"] == pytest.approx(w["planned_distance"], rel=0.05)
    assert w["planned_turn"] == pytest.approx(turn, abs=1e-3)
    assert abs(w["turn"] - w["planned_turn"]) < 0.1
    assert np.all(np.abs(result.torque) <= result.torque_limit + 1e-9)
    assert metrics["max_joint_position_limit_violation"] < 1e-4
    assert len(switches) == 2 * steps  # each foot released and made once per step
    assert largest_switch_step < 10.0, switches
    if name == "talos_walk_push":
        assert [p["impulse"] for p in metrics["pushes"]] == [pytest.approx(10.0)]
        # The push was felt: the CoM left the unpushed walk's path sideways
        # by more than a centimetre, and came back to it.
        unpushed = _run("talos_walk")
        sideways = np.abs(result.com_position[:, 1] - unpushed.com_position[:, 1])
        print(f"  the CoM at most {1e3 * sideways.max():.1f} mm beside the unpushed walk's, "
              f"{1e3 * sideways[-1]:.1f} mm at the end")
        assert sideways.max() > 0.01
        assert sideways[-1] < 0.005
    if name == "talos_walk_replan":
        # A new target while step 2 swings: the three steps started kept, as
        # the straight walk planned them, the run that walk's until then,
        # and no jump in the torque when the plan changes.
        straight = _run("talos_walk")
        [replacement] = w["replacements"]
        print(f"  replaced at {replacement['time']} s, {replacement['steps_kept']} steps kept, torque step "
              f"{replacement['max_torque_step']:.2f} N.m over the next 50 ms")
        assert replacement["steps_kept"] == 3
        for k in range(3):
            assert np.asarray(result.walk.steps()[k].pose) == pytest.approx(np.asarray(straight.walk.steps()[k].pose))
        before = result.time < replacement["time"]
        assert np.array_equal(result.torque[before], straight.torque[before])
        assert not np.allclose(result.torque[~before], straight.torque[~before])
        assert replacement["max_torque_step"] < 10.0
