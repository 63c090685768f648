"""The real-time loop from Python: the simulated robot's step against
Pinocchio's forward dynamics, a robot interface written in Python, and
`orca run` printing the loop's timing."""

import subprocess
import sys
from pathlib import Path

import cmeel
import numpy as np
import pinocchio as pin

import orca

ROOT = Path(__file__).resolve().parents[2]
UR5 = Path(cmeel.__file__).resolve().parent.parent / "cmeel.prefix/share/example-robot-data/robots/ur_description/urdf/ur5_robot.urdf"


def _holding_controller(robot, q):
    controller = orca.optim.Controller("c", robot)
    posture = orca.task.JointAccelerationTask("posture")
    posture.pid().setProportionalGain(100.0)
    posture.pid().setDerivativeGain(20.0)
    controller.addTask(posture)
    posture.setDesired(q + 0.2, np.zeros(q.size), np.zeros(q.size))
    controller.activateTasksAndConstraints()
    return controller


def test_the_simulated_robot_steps_pinocchios_forward_dynamics():
    """One period, semi-implicit Euler: dq1 = dq0 + dt aba(q0, dq0, tau), q1 = q0 + dt dq1."""
    robot = orca.robot.RobotModel()
    robot.loadModelFromFile(str(UR5))
    q0 = np.array([0.3, -1.0, 1.2, -0.5, 0.4, 0.1])
    dt = 0.002
    simulated = orca.runtime.SimulatedRobot(str(UR5), q0, dt)
    assert simulated.readState(robot)
    controller = _holding_controller(robot, q0)
    assert controller.update(0.0, dt)
    tau = controller.getJointTorqueCommand()
    simulated.writeCommand(controller)
    model = pin.buildModelFromUrdf(str(UR5))
    ddq = pin.aba(model, model.createData(), q0, np.zeros(6), tau)
    np.testing.assert_allclose(simulated.jointVelocities(), dt * ddq, atol=1e-9)
    np.testing.assert_allclose(simulated.jointPositions(), q0 + dt * dt * ddq, atol=1e-12)


def test_a_robot_interface_written_in_python_runs_in_the_loop():
    robot = orca.robot.RobotModel()
    robot.loadModelFromFile(str(UR5))
    q = np.array([0.3, -1.0, 1.2, -0.5, 0.4, 0.1])

    class Recorder(orca.runtime.RobotInterface):
        def __init__(self):
            super().__init__()
            self.reads, self.torques = 0, []

        def readState(self, model):
            self.reads += 1
            model.setRobotState(q, np.zeros(6))
            return True

        def writeCommand(self, controller):
            self.torques.append(controller.getJointTorqueCommand())

    recorder = Recorder()
    loop = orca.runtime.RealTimeLoop(_holding_controller(robot, q), robot, recorder, 0.002)
    report = loop.run(50)
    assert report.cycles == 50 and recorder.reads == 50 and len(recorder.torques) == 50
    assert report.failed_cycles == 0 and report.period == 0.002
    assert np.all(np.isfinite(recorder.torques))


def test_orca_run_prints_the_loops_timing():
    done = subprocess.run([sys.executable, "-m", "orca", "run", str(ROOT / "examples" / "panda_reach.yaml"),
                           "--seconds", "1"], capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    out = done.stdout
    assert "running 1000 cycles at 1000 Hz" in out
    assert "scheduling: " in out and ("SCHED_FIFO, priority 80" in out or "SCHED_FIFO refused" in out)
    assert "cycles: 1000, failed: 0" in out
    for label in ("period jitter", "compute time (Controller::update)", "cycle time"):
        line = next(l for l in out.splitlines() if l.startswith(label))
        median = float(line.split("median ")[1].split(" us")[0])
        assert 0.0 < median < 1000.0, line
