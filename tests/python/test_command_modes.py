"""The command modes through simulated drives: examples/panda_reach.yaml with
position servos (joint_position) and with velocity servos (joint_velocity),
at 4 kHz under the 1 kHz controller, reaching every waypoint as in torque
mode; the drive law of joint_impedance giving the torque command at the
measured state, from Python. (go1_stand through joint impedance drives is
in test_quadruped.py.)"""

from pathlib import Path

import numpy as np
import pytest

import orca
from orca.scenario import Scenario

from panda_helpers import NDOF, Q0, panda

EXAMPLES = Path(__file__).resolve().parents[2] / "examples"

# Servo gains per joint: stiff on the four big joints, softer on the light
# wrist and fingers (within what 0.25 ms steps integrate stably).
STIFFNESS = "[10000, 10000, 10000, 10000, 3000, 3000, 600, 1000]"
DAMPING = "[150, 150, 150, 150, 18, 18, 3, 5]"


def _panda_reach_through(tmp_path, mode):
    text = (EXAMPLES / "panda_reach.yaml").read_text()
    keys = f"  command_mode: {mode}\n  drive_stiffness: {STIFFNESS}\n  drive_damping: {DAMPING}\n"
    text = text.replace("  qp_solver: eiquadprog\n", "  qp_solver: eiquadprog\n" + keys, 1)
    text = text.replace("  simulation_timestep: 0.001\n", "  simulation_timestep: 0.00025\n  drive_rate: 4000\n", 1)
    path = tmp_path / f"panda_reach_{mode}.yaml"
    path.write_text(text)
    scenario = Scenario.from_file(path)
    assert str(scenario.controller.getCommandMode()) == mode and scenario.drive_rate == 4000
    return scenario.run()


@pytest.mark.parametrize("mode", ["joint_position", "joint_velocity"])
def test_panda_reach_through_servos_reaches_every_waypoint_within_a_millimetre(tmp_path, mode):
    result = _panda_reach_through(tmp_path, mode)
    metrics = result.metrics()
    assert metrics["solve_failures"] == 0
    waypoints = [w for w in metrics["waypoints"] if w["task"] == "hand"]
    assert len(waypoints) == 4
    print(mode, "waypoint errors [mm]:", [round(1e3 * w["position_error"], 3) for w in waypoints])
    for waypoint in waypoints:
        assert waypoint["position_error"] < 1e-3, waypoint
        assert waypoint["orientation_error"] < 0.01, waypoint
    assert np.all(result.joint_position >= result.position_min)
    assert np.all(result.joint_position <= result.position_max)


def test_joint_impedance_from_python():
    robot = panda(Q0, np.linspace(-0.5, 0.5, NDOF))
    controller = orca.optim.Controller("c", robot)
    posture = orca.task.JointAccelerationTask("posture")
    posture.pid().setProportionalGain(50.0)
    controller.addTask(posture)
    posture.setDesired(Q0 + 0.1, np.zeros(NDOF), np.zeros(NDOF))
    controller.activateTasksAndConstraints()
    kp, kd = np.full(NDOF, 30.0), np.full(NDOF, 2.0)
    controller.setCommandMode(orca.optim.CommandMode.JointImpedance)
    controller.setDriveGains(kp, kd)
    assert controller.update(0.0, 1e-3)
    q, dq = robot.getJointPos(), robot.getJointVel()
    drive = (kp * (controller.getJointPositionCommand() - q) + kd * (controller.getJointVelocityCommand() - dq)
             + controller.getJointFeedforwardTorque())
    np.testing.assert_allclose(drive, controller.getJointTorqueCommand(), atol=1e-9)
    with pytest.raises(RuntimeError, match="drive gains must be 8 finite values >= 0"):
        controller.setDriveGains(np.ones(3), np.ones(3))


def test_a_drive_rate_that_does_not_divide_the_period_is_refused(tmp_path):
    text = (EXAMPLES / "panda_reach.yaml").read_text().replace(
        "  simulation_timestep: 0.001\n", "  simulation_timestep: 0.001\n  drive_rate: 1500\n", 1)
    path = tmp_path / "bad_rate.yaml"
    path.write_text(text)
    problems = Scenario.check_file(path)
    assert any("scenario.drive_rate: expected a rate (Hz) that is a whole multiple" in p for p in problems), problems
