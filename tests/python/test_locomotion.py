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


def _talos_walker(steps=10):
    """A walking controller on Talos at rest, standing as in talos_walk.yaml, walking from 0 s."""
    from pathlib import Path

    from orca.scenario import Scenario

    scenario = Scenario.from_file(Path(__file__).resolve().parents[2] / "examples" / "talos_walk.yaml")
    robot = scenario.robot
    base = np.eye(4)
    base[2, 3] = 1.0223
    robot.setRobotState(base, scenario.configuration.home_posture, np.zeros(6),
                        np.zeros(robot.getNrOfDegreesOfFreedom()), np.array([0.0, 0.0, -9.81]))
    walker = L.WalkingController(*scenario.walk.parts)
    left, right = (np.asarray(robot.getTransform(f)) for f in ("left_sole_link", "right_sole_link"))
    walker.walk(L.FootstepPlan.walk(left, right, steps, 0.15, 0.17), L.WalkTiming(), 0.05, 0.0)
    return walker


@pytest.mark.parametrize("t", [0.5, 3.2, 3.79, 3.9, 11.5])
def test_a_walk_replaced_under_way_keeps_its_steps_and_its_commanded_zmp(t):
    """In the start, a single support (0.2 s in, and 10 ms before its end), a
    double support and the end: the steps started are kept, the commanded
    ZMP (from the same measured state) is the same before and after, and the
    new steps follow."""
    walker = _talos_walker()
    old = walker.plan()
    walker.update(t)
    before = np.array(walker.getCommandedZmp())
    kept = walker.stepsKept(t)
    walker.replace(walker.nextWalk(t, 6, 0.15, 0.17, np.pi / 10), t)
    walker.update(t)
    assert np.array(walker.getCommandedZmp()) == pytest.approx(before, abs=1e-9)
    plan = walker.plan()
    assert plan.size() == kept + 6
    for k in range(kept):
        assert np.asarray(plan.steps()[k].pose) == pytest.approx(np.asarray(old.steps()[k].pose), abs=0.0)
    final = np.asarray(plan.footAfter(L.Side.Left, plan.size()))
    assert np.arctan2(final[1, 0], final[0, 0]) == pytest.approx(np.pi / 2, abs=1e-9)
    assert walker.isWalking(walker.startTime() + walker.pattern().schedule().duration() - 0.01)


def test_a_replacement_the_walk_cannot_take_is_refused_and_the_walk_kept():
    walker = _talos_walker(steps=4)
    t = 2.5  # in step 1's single support
    with pytest.raises(RuntimeError, match="elsewhere than where it stands"):
        walker.replace(walker.plan(), t)
    # 50 ms before a double support's end, 1 m a step backwards: the ZMP
    # would have to leave the stance foot in the next single support.
    with pytest.raises(RuntimeError, match="outside the feet"):
        walker.replace(walker.nextWalk(2.95, 4, -1.0, 0.17), 2.95)
    assert walker.plan().size() == 4
    with pytest.raises(RuntimeError, match="no walk under way"):
        walker.replace(walker.nextWalk(t, 2, 0.1, 0.17), 30.0)
