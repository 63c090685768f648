"""Scenarios in MuJoCo, YAML controllers against Python ones, YAML mistakes, the CLI."""

import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

import orca
from orca.scenario import Scenario

ROOT = Path(__file__).resolve().parents[2]
EXAMPLES = ROOT / "examples"
sys.path.insert(0, str(EXAMPLES / "python"))
from panda_controller import HOME, build_panda_controller  # noqa: E402


@pytest.fixture(scope="module")
def panda_run():
    scenario = Scenario.from_file(EXAMPLES / "panda_reach.yaml")
    return scenario, scenario.run()


def test_yaml_and_python_controllers_give_identical_torques():
    scenario = Scenario.from_file(EXAMPLES / "panda_reach.yaml")
    yaml_robot, yaml_controller = scenario.robot, scenario.controller
    robot, controller = build_panda_controller()
    target = np.eye(4)
    target[:3, :3] = np.diag([1.0, -1.0, -1.0])
    target[:3, 3] = [0.45, 0.2, 0.45]
    for c in (controller, yaml_controller):
        c.getTask("hand").servoController().setDesired(target, np.zeros(6), np.zeros(6))
        c.activateTasksAndConstraints()
    rng = np.random.default_rng(3)
    for k in range(5):
        q = HOME + rng.uniform(-0.05, 0.05, HOME.size)
        qd = rng.uniform(-0.2, 0.2, HOME.size)
        robot.setRobotState(q, qd)
        yaml_robot.setRobotState(q, qd)
        assert controller.update(k * 1e-3, 1e-3) and yaml_controller.update(k * 1e-3, 1e-3)
        tau = controller.getJointTorqueCommand()
        assert np.abs(yaml_controller.getJointTorqueCommand() - tau).max() <= 1e-12 * (1 + np.abs(tau).max())


def test_panda_reach_reaches_every_waypoint_within_limits(panda_run):
    scenario, result = panda_run
    metrics = result.metrics()
    assert metrics["solve_failures"] == 0
    waypoints = [w for w in metrics["waypoints"] if w["task"] == "hand"]
    assert len(waypoints) == 4
    for waypoint in waypoints:
        assert waypoint["position_error"] < 2e-3, waypoint
        assert waypoint["orientation_error"] < 0.01, waypoint
    # No joint ever past its URDF limit, torques within limits at every cycle.
    assert np.all(result.joint_position >= result.position_min)
    assert np.all(result.joint_position <= result.position_max)
    assert np.all(np.abs(result.torque) <= result.torque_limit + 1e-9)
    # The hand really moved: the waypoints are tens of centimetres apart.
    assert metrics["tracking"]["hand"]["position_error_final"] < 2e-3


def test_ur5_scenario_reaches_its_waypoints_and_recovers_from_the_push():
    result = Scenario.from_file(EXAMPLES / "ur5_pick.yaml").run()
    metrics = result.metrics()
    assert metrics["solve_failures"] == 0
    assert len(metrics["waypoints"]) == 3
    for waypoint in metrics["waypoints"]:
        assert waypoint["position_error"] < 2e-3 and waypoint["orientation_error"] < 0.01, waypoint
    push = (result.time > 5.5) & (result.time < 6.0)
    after = result.time > 7.0
    assert result.position_error[push, 0].max() > 1e-3  # the push was felt ...
    assert result.position_error[after, 0].max() < 1e-3  # ... and recovered from
    assert np.all(np.abs(result.torque) <= result.torque_limit + 1e-9)


def problems_of(tmp_path, text):
    path = tmp_path / "config.yaml"
    path.write_text(text)
    return Scenario.check_file(path)


@pytest.mark.parametrize(
    "change, expected",
    [
        (("type: JointAccelerationTask", "type: JointAccelTask"), "controller.tasks[1].type: unknown type 'JointAccelTask'"),
        (("kd: 28", "kdd: 28"), "controller.tasks[0].servo.kdd: unknown key"),
        (("desired_position: [0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785, 0.02]", "desired_position: [0.0, 1.0]"),
         "controller.tasks[1].desired_position: expected a list of 8 numbers, found a list of 2"),
        (("control_frame: panda_hand", "control_frame: panda_palm"),
         "controller.tasks[0].servo.control_frame: RobotModel 'panda': unknown frame 'panda_palm'"),
        (("panda_description/urdf/panda.urdf", "panda_description/urdf/missing.urdf"), "robot.urdf_url: "),
        (("duration: 9.0", "duraton: 9.0"), "scenario.duraton: unknown key"),
        (("- task: hand", "- task: hands"), "scenario.trajectories[0].task: "),
        (("position: [0.45, 0.20, 0.45]", "position: [0.45, 0.20]"),
         "scenario.trajectories[0].waypoints[0].position: expected a list of 3 numbers"),
    ],
)
def test_each_kind_of_mistake_names_its_yaml_path(tmp_path, change, expected):
    text = (EXAMPLES / "panda_reach.yaml").read_text()
    assert change[0] in text
    problems = problems_of(tmp_path, text.replace(change[0], change[1], 1))
    assert any(expected in p for p in problems), problems


def test_every_problem_is_reported_at_once(tmp_path):
    text = (EXAMPLES / "panda_reach.yaml").read_text()
    text = text.replace("kd: 28", "kdd: 28").replace("duration: 9.0", "duraton: 9.0")
    text = text.replace("type: JointTorqueLimitConstraint", "type: TorqueLimits")
    problems = problems_of(tmp_path, text)
    assert len(problems) == 3, problems
    with pytest.raises(RuntimeError, match="3 problems"):
        Scenario.from_file(tmp_path / "config.yaml")


def run_cli(*args):
    return subprocess.run([sys.executable, "-m", "orca", *args], capture_output=True, text=True, cwd=ROOT)


def assert_not_blank(image):
    pixels = np.asarray(image.convert("L"), dtype=float)
    assert pixels.std() > 5.0, "the image is blank"


def test_cli_runs_end_to_end_with_metrics_plots_and_video(tmp_path):
    out = tmp_path / "out"
    video = tmp_path / "run.gif"
    done = run_cli("sim", str(EXAMPLES / "ur5_pick.yaml"), "--out", str(out), "--video", str(video), "--no-progress")
    assert done.returncode == 0, done.stderr
    assert "solve failures: 0" in done.stdout and "controller time per cycle" in done.stdout
    metrics = json.loads((out / "metrics.json").read_text())
    assert metrics["cycles"] == 8000 and metrics["solve_failures"] == 0
    for name in ("tracking.png", "torques.png", "controller_time.png"):
        with Image.open(out / name) as image:
            image.verify()
        with Image.open(out / name) as image:
            assert image.size[0] >= 400 and image.size[1] >= 300
            assert_not_blank(image)
    with Image.open(video) as gif:
        assert gif.n_frames > 20
        gif.seek(gif.n_frames // 2)
        assert_not_blank(gif)


def test_cli_check_lists_problems():
    good = run_cli("check", str(EXAMPLES / "panda_reach.yaml"))
    assert good.returncode == 0 and "valid" in good.stdout
    # The driven joints, in the order of the file's per-joint lists, and the one that follows.
    assert ("joints (8, the order of every per-joint list): panda_joint1, panda_joint2, panda_joint3, panda_joint4, "
            "panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1") in good.stdout
    assert "panda_finger_joint2 follows panda_finger_joint1: q = 1 q_leader + 0" in good.stdout
    bad = run_cli("check", str(ROOT / "tests" / "python" / "does_not_exist.yaml"))
    assert bad.returncode == 1 and "cannot open the file" in bad.stdout


def test_python_examples_run():
    done = subprocess.run([sys.executable, str(EXAMPLES / "python" / "mujoco_loop.py"), "--duration", "2"],
                          capture_output=True, text=True, cwd=EXAMPLES / "python")
    assert done.returncode == 0, done.stderr
    final = float(done.stdout.strip().splitlines()[-1].split()[-2])
    assert final < 1.0  # mm


def test_an_object_activated_by_an_event_starts_inactive(tmp_path):
    text = (EXAMPLES / "ur5_pick.yaml").read_text().replace(
        "  events:\n", "  events:\n    - {time: 1.0, activate: small_torques}\n")
    path = tmp_path / "late.yaml"
    path.write_text(text)
    for duration, state in ((0.5, orca.common.TaskState.Init), (1.5, orca.common.TaskState.Activated)):
        scenario = Scenario.from_file(path)
        scenario.duration = duration
        scenario.run()
        assert scenario.controller.getTask("small_torques").getState() == state


def test_simulation_timestep_must_divide_the_controller_period(tmp_path):
    text = (EXAMPLES / "ur5_pick.yaml").read_text().replace("  duration: 8.0\n",
                                                            "  duration: 8.0\n  simulation_timestep: 0.0007\n")
    problems = problems_of(tmp_path, text)
    assert any("scenario.simulation_timestep: expected a timestep > 0 dividing controller_period" in p
               for p in problems), problems


def test_a_bad_urdf_is_the_only_problem_reported(tmp_path):
    text = (EXAMPLES / "panda_reach.yaml").read_text().replace("urdf/panda.urdf", "urdf/missing.urdf")
    problems = problems_of(tmp_path, text)
    assert len(problems) == 1 and problems[0].startswith("robot.urdf_url: "), problems


def test_panda_priorities_exchange_smoothly_and_the_posture_wins():
    result = Scenario.from_file(EXAMPLES / "panda_priorities.yaml").run()
    metrics = result.metrics()
    assert metrics["solve_failures"] == 0
    # Hand above posture: the hand reaches its waypoint although they conflict.
    assert metrics["waypoints"][0]["position_error"] < 2e-3
    # After the exchange (3 s to 4.5 s) the posture is above: the hand gives way.
    assert result.position_error[result.time > 5.0, 0].min() > 0.1
    # The command stays continuous through the exchange.
    steps = np.abs(np.diff(result.torque, axis=0)).max()
    assert steps < 1.0, steps
    assert np.all(np.abs(result.torque) <= result.torque_limit + 1e-9)


def test_priority_events_are_checked(tmp_path):
    text = (EXAMPLES / "panda_priorities.yaml").read_text()
    problems = problems_of(tmp_path, text.replace("exchange_priorities: [hand, posture]", "exchange_priorities: [hand, elbow]"))
    assert any("scenario.events[0].exchange_priorities" in p and "elbow" in p for p in problems), problems
    problems = problems_of(tmp_path, text.replace("resolution_strategy: Generalized", "resolution_strategy: OneLevelWeighted"))
    assert any("Generalized" in p for p in problems), problems
    problems = problems_of(tmp_path, text.replace("lower: posture, value: 1.0", "lower: posture, value: 2.0"))
    assert any("controller.task_priorities[0].value" in p and "[0, 1]" in p for p in problems), problems
