"""The ``orca`` command line (also ``python -m orca``).

    orca sim SCENARIO.yaml [--out DIR] [--video FILE] [--log FILE] [--viewer] [--without C...]   run a scenario
    orca check CONFIG.yaml                              report every problem of a file
    orca run CONFIG.yaml                                the real-time loop against a simulated robot
    orca log summary FILE | plot FILE [TASK...]         read a per-cycle log
    orca --cmake-prefix-path                            what CMake needs to find_package(orca)
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path


def _summary(metrics, torque_limit_names):
    lines = [f"cycles: {metrics['cycles']} ({metrics['duration']:.3f} s), solve failures: {metrics['solve_failures']}"]
    for name, t in metrics["tracking"].items():
        lines.append(
            f"task {name}: position error RMS {1e3 * t['position_error_rms']:.3f} mm, final "
            f"{1e3 * t['position_error_final']:.3f} mm; orientation error RMS {t['orientation_error_rms']:.4f} rad, "
            f"final {t['orientation_error_final']:.4f} rad")
        if "position_error_max_outside_pushes" in t:
            lines.append(f"  outside the pushes (and {metrics['push_recovery_s']:.1f} s after them): at most "
                         f"{1e3 * t['position_error_max_outside_pushes']:.3f} mm, "
                         f"{t['orientation_error_max_outside_pushes']:.4f} rad")
    for wp in metrics["waypoints"]:
        if "orientation_error" in wp:
            lines.append(f"  waypoint {wp['task']}[{wp['index']}] at {wp['time']:.3f} s: "
                         f"{1e3 * wp['position_error']:.3f} mm, {wp['orientation_error']:.4f} rad")
        elif "position_error" in wp:
            lines.append(f"  waypoint {wp['task']}[{wp['index']}] at {wp['time']:.3f} s: "
                         f"{1e3 * wp['position_error']:.3f} mm")
        else:
            lines.append(f"  waypoint {wp['task']}[{wp['index']}] at {wp['time']:.3f} s: "
                         f"max joint error {wp['joint_error']:.4f}")
    ratios = metrics["peak_torque_over_limit_per_joint"]
    worst = max(range(len(ratios)), key=lambda j: ratios[j])
    lines.append(f"peak torque: {100 * metrics['peak_torque_over_limit']:.1f} % of the limit "
                 f"(joint {torque_limit_names[worst]})")
    lines.append(f"joint position limit violation: {metrics['max_joint_position_limit_violation']:.2e}")
    lines.append(f"largest torque change in one cycle: {metrics['max_torque_step']:.2f} N.m")
    if "com_error_max_outside_pushes" in metrics:
        lines.append(f"CoM error: max {1e3 * metrics['com_error_max_outside_pushes']:.2f} mm outside pushes "
                     f"(and {metrics['push_recovery_s']:.1f} s after them), {1e3 * metrics['com_error_max']:.2f} mm overall; "
                     f"lowest CoM height {metrics['min_com_height']:.3f} m")
    for name, drift in metrics.get("contact_drift_max", {}).items():
        lines.append(f"contact {name}: largest drift while established {1e3 * drift:.3f} mm")
    for switch in metrics.get("contact_switches", []):
        lines.append(f"contact {switch['contact']} {'made' if switch['activate'] else 'released'} at "
                     f"{switch['time']:.2f} s: largest torque change in one cycle {switch['max_torque_step']:.2f} N.m")
    for push in metrics.get("pushes", []):
        lines.append(f"push at {push['time']:.2f} s on {push['body']}: {push['force']} N for {push['duration']} s "
                     f"({push['impulse']:.2f} N.s, {push['velocity_change']:.2f} m/s for the whole robot)")
    if "walk" in metrics:
        w = metrics["walk"]
        lines.append(f"walk: {w['steps']} steps, {w['distance']:.3f} m of {w['planned_distance']:.3f} m planned, "
                     f"turned {w['turn']:.3f} rad of {w['planned_turn']:.3f}; each foot landed within "
                     f"{1e3 * w['max_landing_position_error']:.1f} mm and {w['max_landing_yaw_error']:.3f} rad of its "
                     f"footstep; the base at most {1e3 * w['base_height_drop_max']:.1f} mm below its start")
    if "collision" in metrics:
        c = metrics["collision"]
        margin = f" (minimum set {1e3 * c['minimum_distance_set']:.1f} mm)" if c["minimum_distance_set"] is not None else ""
        lines.append(f"collisions: smallest distance {1e3 * c['min_distance']:.1f} mm in MuJoCo{margin}, "
                     f"{c['contact_cycles']} cycles with a contact")
        for contact in c["first_contacts"]:
            lines.append(f"  contact {contact['geoms'][0]} - {contact['geoms'][1]} from {contact['time']:.3f} s")
    ct = metrics["controller_time_us"]
    lines.append(f"controller time per cycle: median {ct['median']:.1f} us, p99 {ct['p99']:.1f} us, "
                 f"max {ct['max']:.1f} us")
    return "\n".join(lines)


def _sim(args):
    from .scenario import Scenario

    scenario = Scenario.from_file(args.scenario)
    for warning in scenario.load_warnings():
        print(f"warning: {warning}")
    if args.without:
        scenario.remove_constraints(args.without)
        print(f"without {', '.join(args.without)}")
    print("\n".join(_joints(scenario.robot)))
    if args.viewer:
        return _sim_with_viewer(args, scenario)
    recorder = None
    if args.video:
        from .video import VideoRecorder

        recorder = VideoRecorder(args.video)
    result = scenario.run(progress=not args.no_progress, record_frames=recorder, log=args.log)
    metrics = result.metrics()
    print(_summary(metrics, scenario.robot.getJointNames()))
    if args.log:
        dropped = f", {result.log_dropped_cycles} cycles dropped" if result.log_dropped_cycles else ""
        print(f"wrote {args.log} (every cycle{dropped}; orca log summary {args.log})")
    if args.out:
        from .plots import write_plots

        out = Path(args.out)
        out.mkdir(parents=True, exist_ok=True)
        (out / "metrics.json").write_text(json.dumps(metrics, indent=2))
        for path in write_plots(result, out):
            print(f"wrote {path}")
        print(f"wrote {out / 'metrics.json'}")
    if recorder is not None:
        print(f"wrote {recorder.finish()}")
    return 0 if metrics["solve_failures"] == 0 else 1


def _sim_with_viewer(args, scenario):
    """The scenario under the live view, again from its start at each restart;
    at its end the view stays, paused, until a restart or Ctrl+C."""
    from .scenario import Scenario
    from .viewer import Viewer

    port = args.port
    while True:
        viewer = Viewer(scenario.controller, port=port, speed=args.speed, restartable=True)
        port = viewer.port
        print(f"the view: {viewer.url} (Ctrl+C ends)")
        try:
            result = scenario.run(progress=False, log=args.log, viewer=viewer)
            if not result.restarted:
                print(_summary(result.metrics(), scenario.robot.getJointNames()))
                viewer.pause()
                while not viewer.restart_requested:
                    time.sleep(0.1)
        except KeyboardInterrupt:
            viewer.close()
            return 0
        viewer.close()
        scenario = Scenario.from_file(args.scenario)


def _joints(robot):
    """The driven joints in the order of every per-joint list of the file, and
    the joints that follow them (URDF <mimic>)."""
    names = robot.getJointNames()
    lines = [f"joints ({len(names)}, the order of every per-joint list): {', '.join(names)}"]
    for mimic in robot.getMimicJoints():
        lines.append(f"{mimic.name} follows {mimic.leader}: q = {mimic.multiplier:g} q_leader + {mimic.offset:g}")
    return lines


def _check(args):
    from .scenario import Scenario

    problems, warnings, robot = Scenario.inspect_file(args.config)
    for warning in warnings:
        print(f"warning: {warning}")
    if robot is not None and robot.isInitialized():
        print("\n".join(_joints(robot)))
    if not problems:
        print(f"{args.config}: valid")
        return 0
    print(f"{len(problems)} problem{'s' if len(problems) > 1 else ''} in {args.config}:")
    for problem in problems:
        print(f"  {problem}")
    return 1


def _run(args):
    """The controller of a configuration or scenario file in the real-time loop,
    against the simulated robot (its fixed base at the file's initial posture)."""
    from . import runtime
    from .scenario import Scenario

    scenario = Scenario.from_file(args.config)
    robot, controller = scenario.robot, scenario.controller
    if robot.isFloatingBase():
        raise RuntimeError("orca run simulates a fixed-base robot; this file's robot has a floating base")
    period = args.period
    simulated = runtime.SimulatedRobot(robot.getUrdfUrl(), scenario.initial_posture, period, args.substeps)
    controller.activateTasksAndConstraints()
    loop = runtime.RealTimeLoop(controller, robot, simulated, period)
    if not args.no_realtime:
        loop.requestRealTime(args.priority)
    cycles = max(1, int(round(args.seconds / period)))
    print(f"running {cycles} cycles at {1.0 / period:g} Hz ({args.seconds:g} s) against the simulated robot ...")
    report = loop.run(cycles)
    print(_loop_summary(report))
    return 0


def _log_summary(args):
    from .log import Log, summary

    print("\n".join(summary(Log.read(args.file))))
    return 0


def _log_plot(args):
    from .log import Log, plot

    out = args.out or str(Path(args.file).with_suffix(".png"))
    print(f"wrote {plot(Log.read(args.file), args.tasks, out)}")
    return 0


def _loop_summary(report):
    lines = [f"scheduling: {report.scheduling}; memory {'locked' if report.memory_locked else 'not locked'}",
             f"cycles: {report.cycles}, failed: {report.failed_cycles}, overruns: {report.overruns} "
             f"({report.missed_periods} periods missed)"]
    for name, label in (("jitter", "period jitter (wake-up after the period's start)"),
                        ("compute", "compute time (Controller::update)"),
                        ("cycle", "cycle time (read, update, write)")):
        s = getattr(report, name)
        lines.append(f"{label}: median {s.median:.1f} us, p99 {s.p99:.1f} us, max {s.max:.1f} us")
    return "\n".join(lines)


def main(argv=None):
    parser = argparse.ArgumentParser(prog="orca", description="ORCA whole-body controller")
    parser.add_argument("--cmake-prefix-path", action="store_true",
                        help="print what a C++ project puts on CMAKE_PREFIX_PATH to find_package(orca)")
    commands = parser.add_subparsers(dest="command")
    sim = commands.add_parser("sim", help="run a scenario in closed loop in MuJoCo")
    sim.add_argument("scenario", help="scenario YAML file")
    sim.add_argument("--out", help="directory for metrics.json and the plots")
    sim.add_argument("--video", help="render the run offscreen to FILE (.gif or .mp4)")
    sim.add_argument("--no-progress", action="store_true", help="no progress bar")
    sim.add_argument("--log", help="record every cycle to FILE (CSV: orca log summary|plot FILE)")
    sim.add_argument("--without", nargs="+", metavar="CONSTRAINT",
                     help="run without these constraints (the simulated world keeps their obstacles)")
    sim.add_argument("--viewer", action="store_true",
                     help="show the run live in a web page on 127.0.0.1 (drag targets, pause, step, push)")
    sim.add_argument("--port", type=int, default=8080, help="the web view's port (8080, or the next free one)")
    sim.add_argument("--speed", type=float, default=1.0,
                     help="the web view's pace, times real time (1; 0 for as fast as it computes)")
    sim.set_defaults(run=_sim)
    check = commands.add_parser("check", help="validate a configuration or scenario file, reporting every problem")
    check.add_argument("config", help="YAML file")
    check.set_defaults(run=_check)
    run = commands.add_parser("run", help="run a controller in the real-time loop against a simulated robot, "
                                          "printing the loop's timing")
    run.add_argument("config", help="configuration or scenario YAML file (a fixed-base robot)")
    run.add_argument("--seconds", type=float, default=10.0, help="how long to run (10)")
    run.add_argument("--period", type=float, default=0.001, help="the loop's period in s (0.001)")
    run.add_argument("--substeps", type=int, default=1, help="simulation steps per period (1)")
    run.add_argument("--priority", type=int, default=80, help="SCHED_FIFO priority asked for (80)")
    run.add_argument("--no-realtime", action="store_true", help="do not ask for SCHED_FIFO and locked memory")
    run.set_defaults(run=_run)
    log = commands.add_parser("log", help="read a per-cycle log (orca sim --log, or any program's, in its columns)")
    log_commands = log.add_subparsers(dest="log_command", required=True)
    log_summary = log_commands.add_parser("summary", help="failures, solver figures, residuals, wrenches, torques")
    log_summary.add_argument("file", help="CSV log")
    log_summary.set_defaults(run=_log_summary)
    log_plot = log_commands.add_parser("plot", help="the tasks' residuals, the torques and the solver over time")
    log_plot.add_argument("file", help="CSV log")
    log_plot.add_argument("tasks", nargs="*", help="the tasks to plot (every task if none)")
    log_plot.add_argument("--out", help="the PNG to write (FILE with .png by default)")
    log_plot.set_defaults(run=_log_plot)
    args = parser.parse_args(argv)
    if args.cmake_prefix_path:
        from . import _paths

        print(";".join(_paths.cmake_prefix_path()))
        return 0
    if args.command is None:
        parser.print_help()
        return 2
    try:
        return args.run(args)
    except RuntimeError as error:
        print(f"error: {error}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
