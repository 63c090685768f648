"""orca.locomotion from Python: a footstep plan, its schedule, the DCM CoM
pattern and a swing trajectory, against the same closed forms as the C++
tests (the pendulum's ZMP from the CoM, rest at both ends)."""

import numpy as np
import pytest

import orca

L = orca.locomotion


def ground(x, y, yaw=0.0):
    pose = np.eye(4)
    pose[:2, :2] = [[np.cos(yaw), -np.sin(yaw)], [np.sin(yaw), np.cos(yaw)]]
    pose[:2, 3] = [x, y]
    return pose


def test_a_walk_its_pattern_and_a_swing():
    plan = L.FootstepPlan.walk(ground(0, 0.085), ground(0, -0.085), steps=6, length=0.2, width=0.17,
                               first=L.Side.Left)
    steps = plan.steps()
    assert [s.side for s in steps] == [L.Side.Left, L.Side.Right] * 3
    assert steps[-1].pose[0, 3] == pytest.approx(1.0) and steps[-2].pose[0, 3] == pytest.approx(1.0)
    schedule = L.WalkSchedule(6, L.WalkTiming())
    assert schedule.phaseAt(-1.0).kind == L.WalkSchedule.Kind.Start
    assert schedule.phaseAt(1.2).kind == L.WalkSchedule.Kind.Single and schedule.phaseAt(1.2).step == 0
    pattern = L.DcmComPattern(plan, schedule, np.array([0.0, 0.0, 0.88]), 9.81)
    w, h = pattern.omega(), 1e-4
    for t in np.linspace(0.05, schedule.duration() - 0.05, 40):
        a, b, c = (pattern.sample(t + d) for d in (-h, 0.0, h))
        zmp = b.com[:2] - (a.com[:2] - 2 * b.com[:2] + c.com[:2]) / h**2 / w**2
        assert zmp == pytest.approx(b.zmp[:2], abs=1e-5)
    end = pattern.sample(schedule.duration())
    assert end.com[:2] == pytest.approx([1.0, 0.0], abs=1e-3)
    assert np.linalg.norm(end.com_velocity) < 3e-3
    swing = L.SwingTrajectory(steps[0].pose, steps[2].pose, 0.05, 0.8)
    pose, velocity, acceleration = swing.sample(0.8)
    assert pose == pytest.approx(steps[2].pose) and np.linalg.norm(velocity) + np.linalg.norm(acceleration) < 1e-12
    assert swing.sample(0.4)[0][2, 3] == pytest.approx(0.05)
    with pytest.raises(RuntimeError, match="alternate"):
        L.FootstepPlan(ground(0, 0.085), ground(0, -0.085), [L.Footstep(L.Side.Left, ground(0.1, 0.085))] * 2)
