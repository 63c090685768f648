"""The per-cycle log from Python and the command line: `orca sim --log`, the
file read back against what the scenario measured, `orca log summary` and
`orca log plot`, and a log written by hand (from any source)."""

import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from orca.log import Log, summary
from orca.scenario import Scenario

ROOT = Path(__file__).resolve().parents[2]
EXAMPLES = ROOT / "examples"


def short_scenario(tmp_path, name="talos_one_leg.yaml", duration=1.0):
    text = (EXAMPLES / name).read_text()
    path = tmp_path / name
    scenario = Scenario.from_file(EXAMPLES / name)
    path.write_text(text.replace(f"duration: {scenario.duration}", f"duration: {duration}", 1))
    return path


def orca(*args):
    return subprocess.run([sys.executable, "-m", "orca", *map(str, args)], capture_output=True, text=True,
                          timeout=600)


def test_a_scenarios_log_holds_every_cycle_as_the_run_measured(tmp_path):
    scenario = Scenario.from_file(short_scenario(tmp_path))
    path = tmp_path / "talos.csv"
    result = scenario.run(log=path)
    log = Log.read(path)
    assert len(log) == len(result.time) == 1000
    assert np.array_equal(log["time"], result.time)
    assert np.array_equal(log["return_code"] != 0, result.failures)
    tau = np.column_stack([log[f"tau.{j}"] for j in scenario.robot.getJointNames()])
    assert np.array_equal(tau, result.torque)  # 17 significant digits: the same doubles
    # Each contact's normal force carries the robot: their sum is its weight (the CoM barely accelerates).
    weight = scenario.robot.getTotalMass() * 9.81
    total_fz = sum(log[f"wrench.{c}.fz"] for c in log.wrenches())
    assert np.allclose(total_fz[100:], weight, rtol=0.02)
    assert set(log.tasks()) == {t.getName() for t in scenario.controller.getTasks()}
    assert np.all(log["qp_variables"] > 0) and np.all(log["qp_solve_time"] > 0)


def test_the_command_line_records_summarises_and_plots(tmp_path):
    path = tmp_path / "run.csv"
    done = orca("sim", short_scenario(tmp_path, "panda_reach.yaml", 0.5), "--log", path, "--no-progress")
    assert done.returncode == 0, done.stderr
    assert f"wrote {path}" in done.stdout
    done = orca("log", "summary", path)
    assert done.returncode == 0, done.stderr
    assert "500 cycles" in done.stdout and "failed cycles: 0" in done.stdout
    assert "task hand: residual" in done.stdout
    png = tmp_path / "hand.png"
    done = orca("log", "plot", path, "hand", "--out", png)
    assert done.returncode == 0, done.stderr
    image = np.asarray(Image.open(png).convert("L"))
    assert image.std() > 10  # lines drawn, not a blank page
    done = orca("log", "plot", path, "no_such_task")
    assert done.returncode == 2 and "no task no_such_task" in done.stderr and "hand" in done.stderr


def test_a_log_from_another_source_reads_and_summarises(tmp_path):
    """Any program writing the columns (a robot's loop, say): only `time` is required."""
    path = tmp_path / "robot.csv"
    lines = ["time,return_code,task.reach.weight,task.reach.residual,tau.j1"]
    lines += [f"{k * 0.001},{int(k >= 900)},1,{np.exp(-k * 0.001)},{np.sin(k * 0.001)}" for k in range(1000)]
    path.write_text("\n".join(lines) + "\n")
    text = "\n".join(summary(Log.read(path)))
    assert "1000 cycles" in text and "failed cycles: 100" in text
    assert "NotSolvedYet: 100" in text  # return code 1, named
    assert "task reach: residual median" in text


def test_a_file_that_is_not_a_log_is_refused_with_its_name(tmp_path):
    path = tmp_path / "notes.csv"
    path.write_text("a,b\n1,2\n")
    with pytest.raises(RuntimeError, match="notes.csv: not a log"):
        Log.read(path)
    path.write_text("time,x\n0.0,1\n0.1\n")
    with pytest.raises(RuntimeError, match="2 numbers"):
        Log.read(path)
