"""orca beside PlaCo, both called from Python, and orca's C++ cycle beside
them: time per control cycle (state in, solve, torque out) on the Panda
reach and Talos balance scenarios of bench/bench_controller.cc, the
contestants of a scenario timed in turns in one run.

    make bench-python        # PlaCo's environment made once, then this script

or by hand:

    bash bench/python/setup-placo.sh build/placo-venv        # once
    OMP_NUM_THREADS=1 python3 bench/python/peers.py

Run with the python where `import orca` works. The contestants of a scenario:

  orca, Python     orca's bindings, the cycle called from Python, the
                   scenario's reference and simulation in Python between cycles;
  PlaCo, Python    PlaCo's DynamicsSolver in a worker process of PlaCo's own
                   virtual environment (placo_worker.py), the same loop;
  orca, C++        bench/bench_controller.cc's own cycle, one process per turn;

and two diagnostic rows, each Python contestant with its timed cycles back to
back (cycles.Runner). All take turns of --turn timed cycles after a few
untimed ones, as bench_controller.cc does, so that their medians and ratios
come from the same minutes of this machine, whose speed drifts.
"""

import argparse
import json
import os
import subprocess

os.environ.setdefault("OMP_NUM_THREADS", "1")  # before numpy loads its BLAS

import numpy as np

import orca

import panda_reach
import talos_balance
from cycles import Runner
from orca_contestants import OrcaPandaReach, OrcaTalosBalance

HERE = os.path.dirname(os.path.abspath(__file__))
REPOSITORY = os.path.dirname(os.path.dirname(HERE))
PANDA_URL = "package://example-robot-data/robots/panda_description/urdf/panda.urdf"
TALOS_YAML = os.path.join(REPOSITORY, "examples", "talos_balance.yaml")
REWARM = 5  # untimed cycles opening each turn (bench_controller.cc's kRewarm)


def percentile(sorted_times, p):
    """bench_controller.cc's percentile: the sorted sample at rank p * n."""
    return sorted_times[min(len(sorted_times) - 1, int(p * len(sorted_times)))]


# --- the contestants, as the turns see them ---------------------------------

class LocalContestant:
    """A contestant of this process (orca's Python cycle)."""

    def __init__(self, label, contestant, back_to_back=False):
        self.label = label
        self.runner = Runner(contestant, back_to_back)
        self.times = []

    def run(self, count, timed):
        self.times += self.runner.run(count, timed)

    def timing(self):
        times = sorted(self.times)
        return {"median": percentile(times, 0.5), "p99": percentile(times, 0.99), "max": times[-1],
                "failures": self.runner.failures}

    def report(self):
        return {"tracking": self.runner.contestant.tracking.summary(), "qp": self.runner.contestant.qp_size()}


class PlacoWorker:
    """The worker process in PlaCo's virtual environment, and its requests."""

    def __init__(self, python, package_root):
        # Pinocchio resolves the descriptions' package:// meshes below ROS_PACKAGE_PATH.
        environment = dict(os.environ, ROS_PACKAGE_PATH=package_root)
        self.process = subprocess.Popen([python, os.path.join(HERE, "placo_worker.py")], stdin=subprocess.PIPE,
                                        stdout=subprocess.PIPE, text=True, env=environment)

    def ask(self, request):
        self.process.stdin.write(json.dumps(request) + "\n")
        self.process.stdin.flush()
        line = self.process.stdout.readline()
        if not line:
            raise RuntimeError(f"the PlaCo worker stopped (exit code {self.process.wait()})")
        reply = json.loads(line)
        if "error" in reply:
            raise RuntimeError("the PlaCo worker failed:\n" + reply["error"])
        return reply

    def close(self):
        self.process.stdin.close()
        self.process.wait()


class PlacoContestant:
    """A contestant of the PlaCo worker: each turn one request, its times back."""

    def __init__(self, label, worker, scenario, params, back_to_back=False):
        self.label = label
        self.worker = worker
        self.name = label + " " + scenario
        worker.ask({"setup": self.name, "scenario": scenario, "params": params, "back_to_back": back_to_back})
        self.times = []
        self.failures = 0

    def run(self, count, timed):
        self.times += self.worker.ask({"run": self.name, "count": count, "timed": timed})["times"]

    def timing(self):
        times = sorted(self.times)
        return {"median": percentile(times, 0.5), "p99": percentile(times, 0.99), "max": times[-1],
                "failures": self.worker.ask({"report": self.name})["failures"]}

    def report(self):
        reply = self.worker.ask({"report": self.name})
        return {"tracking": reply["tracking"], "qp": reply["qp"]}


class CppContestant:
    """bench_controller's orca, eiquadprog, on the same scenario: each turn is
    one run of it whose timed cycles are those of the Python contestants'
    turn (its warm-up runs the scenario up to there), so that every
    contestant is timed over the same stretch of the trajectory.

    bench_controller prints each run's median, p99 and max only: the row
    gives the median of the turns' medians and of their p99s, and the
    largest of their maxima."""

    def __init__(self, label, binary, scenario, library_path):
        self.label = label
        self.command = [binary, "--scenario", scenario, "--backend", "eiquadprog"]
        self.row_start = f"| {scenario} | orca, eiquadprog |"
        self.environment = dict(os.environ, LD_LIBRARY_PATH=library_path, OMP_NUM_THREADS="1")
        self.cycles_run = 0
        self.turns = []
        self.qp = None

    def run(self, count, timed):
        if timed:
            # bench_controller opens its turn with REWARM untimed cycles of its own.
            self.turns.append(self._time(count, self.cycles_run - REWARM))
        self.cycles_run += count

    def _time(self, cycles, warmup):
        output = subprocess.run(self.command + ["--cycles", str(cycles), "--warmup", str(warmup)],
                                env=self.environment, capture_output=True, text=True, check=True).stdout
        row = next(line for line in output.splitlines() if line.startswith(self.row_start))
        cells = [cell.strip() for cell in row.strip("|").split("|")]
        self.qp = f"eiquadprog: {cells[2]} variables, {cells[3]} equalities, {cells[4]} inequalities"
        return {"median": float(cells[5]), "p99": float(cells[6]), "max": float(cells[7]), "failures": int(cells[9])}

    def timing(self):
        return {"median": float(np.median([turn["median"] for turn in self.turns])),
                "p99": float(np.median([turn["p99"] for turn in self.turns])),
                "max": max(turn["max"] for turn in self.turns),
                "failures": sum(turn["failures"] for turn in self.turns)}

    def report(self):
        return {"tracking": None, "qp": self.qp}


def time_in_turns(contestants, cycles, warmup, turn):
    """Every contestant's warm-up, then turns of `turn` timed cycles, each
    opened by REWARM untimed ones in which it takes back the caches."""
    for contestant in contestants:
        contestant.run(warmup, False)
    for done in range(0, cycles, turn):
        for contestant in contestants:
            contestant.run(REWARM, False)
            contestant.run(min(turn, cycles - done), True)


# --- the scenarios -----------------------------------------------------------

def scenario_contestants(args, worker, scenario, make_orca, params):
    """orca from Python and PlaCo, each also back to back, then orca's C++
    cycle: the contestants of one scenario, in the order of the table."""
    contestants = [
        LocalContestant("orca, Python", make_orca()),
        PlacoContestant("PlaCo, Python", worker, scenario, params),
        LocalContestant("orca, Python, back to back", make_orca(), back_to_back=True),
        PlacoContestant("PlaCo, Python, back to back", worker, scenario, params, back_to_back=True),
    ]
    if not args.no_cpp:
        contestants.append(CppContestant("orca, C++", args.bench_controller, scenario, args.library_path))
    return contestants


def panda_contestants(args, worker, panda_urdf):
    """The Panda without <mimic> (9 dofs) on every side: PlaCo ignores the tag,
    as TSID does, and bench_controller gives this same copy to orca."""
    return scenario_contestants(args, worker, "panda_reach", lambda: OrcaPandaReach(panda_urdf),
                                {"urdf_path": panda_urdf})


def talos_contestants(args, worker):
    params = talos_balance.parameters(TALOS_YAML)
    params["urdf_path"] = orca.robot.resolvePackageUri(params["urdf_url"])
    return scenario_contestants(args, worker, "talos_balance", lambda: OrcaTalosBalance(TALOS_YAML), params)


# --- the report --------------------------------------------------------------

def print_timings(results):
    print("| scenario | controller | median [us] | p99 [us] | max [us] | failures "
          "| orca-Python / PlaCo (median) | orca-Python - orca-C++ (median) [us] |")
    print("|---|---|---|---|---|---|---|---|")
    for scenario, rows in results:
        timings = {label: timing for label, timing, _ in rows}
        for label, timing, _ in rows:
            ratio = difference = ""
            if label == "orca, Python":
                ratio = f"{timing['median'] / timings['PlaCo, Python']['median']:.2f}"
                if "orca, C++" in timings:
                    difference = f"{timing['median'] - timings['orca, C++']['median']:.1f}"
            if label.endswith("back to back"):
                label += " (diagnostic)"
            print(f"| {scenario} | {label} | {timing['median']:.1f} | {timing['p99']:.1f} | {timing['max']:.1f} "
                  f"| {timing['failures']} | {ratio} | {difference} |")


def print_tracking(results):
    print("\nTracking (every cycle of the run, timed or not): the hand's distance to its target on the "
          "Panda, the CoM's to its reference on Talos; settled: past the first 2 s.\n")
    print("| scenario | controller | mean [mm] | max [mm] | settled mean [mm] | settled max [mm] |")
    print("|---|---|---|---|---|---|")
    for scenario, rows in results:
        for label, _, report in rows:
            tracking = report["tracking"]
            if tracking and not label.endswith("back to back"):
                print(f"| {scenario} | {label} | {tracking['mean_mm']:.3f} | {tracking['max_mm']:.3f} "
                      f"| {tracking['settled_mean_mm']:.3f} | {tracking['settled_max_mm']:.3f} |")


def print_problems(results):
    print("\nThe QP each solver gets (on the last cycle):\n")
    print("| scenario | controller | QP |")
    print("|---|---|---|")
    for scenario, rows in results:
        for label, _, report in rows:
            if not label.endswith("back to back"):
                print(f"| {scenario} | {label} | {report['qp']} |")


def parse_arguments():
    cmeel_lib = os.path.join(orca.robot.packageSearchRoots()[0], os.pardir, "lib")
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--placo-python", default=os.path.join(REPOSITORY, "build", "placo-venv", "bin", "python"),
                        help="the python of PlaCo's virtual environment (setup-placo.sh)")
    parser.add_argument("--cycles", type=int, default=10000, help="timed cycles per contestant")
    parser.add_argument("--warmup", type=int, default=500, help="untimed cycles before the turns")
    parser.add_argument("--turn", type=int, default=500, help="timed cycles per turn")
    parser.add_argument("--scenario", choices=["panda_reach", "talos_balance"], action="append",
                        help="the scenarios to time (default: both)")
    parser.add_argument("--bench-controller", default=os.path.join(REPOSITORY, "build", "bench", "bench_controller"),
                        help="bench/bench_controller.cc, built beforehand (the orca, C++ row)")
    parser.add_argument("--library-path",
                        default=":".join([os.path.join(os.path.dirname(orca.__file__), "lib"),
                                          os.path.normpath(cmeel_lib)]),
                        help="bench_controller's LD_LIBRARY_PATH; by default the liborca the Python module "
                             "loads comes first, so that both orca rows run the same library")
    parser.add_argument("--no-cpp", action="store_true", help="without the orca, C++ row")
    parser.add_argument("--cpu", type=int, default=max(os.sched_getaffinity(0)),
                        help="the processor every contestant runs on (-1: wherever the system puts them)")
    return parser.parse_args()


def pin_to(cpu):
    """Runs this process, and the worker and bench_controller it starts, on
    one processor. The contestants never run at once, so they lose nothing;
    and this machine's two processors are not always as fast as each other
    (they are shared with other machines'): left to the scheduler, the driver
    and the worker may sit on different ones for a whole run."""
    if cpu >= 0:
        os.sched_setaffinity(0, {cpu})


def main():
    args = parse_arguments()
    pin_to(args.cpu)
    panda_path = orca.robot.resolvePackageUri(PANDA_URL)
    package_root = panda_path[:panda_path.find("/example-robot-data/")]
    panda_urdf = panda_reach.independent_fingers_urdf(panda_path)
    worker = PlacoWorker(args.placo_python, package_root)
    builders = {"panda_reach": lambda: panda_contestants(args, worker, panda_urdf),
                "talos_balance": lambda: talos_contestants(args, worker)}
    results = []
    try:
        for scenario in args.scenario or ["panda_reach", "talos_balance"]:
            contestants = builders[scenario]()
            time_in_turns(contestants, args.cycles, args.warmup, args.turn)
            results.append((scenario, [(c.label, c.timing(), c.report()) for c in contestants]))
    finally:
        worker.close()
        os.unlink(panda_urdf)
    print_timings(results)
    print_tracking(results)
    print_problems(results)


if __name__ == "__main__":
    main()
