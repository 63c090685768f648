"""Long runs in MuJoCo, 60 s of simulated time each at 1 kHz (not part of the tests):

- talos: Talos standing (examples/talos_balance.yaml's controller) under random
  horizontal pushes on the torso, up to --max-push N for 0.1 s, one every 1 to 2 s;
- panda: the Panda (examples/panda_reach.yaml's controller, with the position and
  velocity limits added, no floor) sent every 1.5 s to a random target,
  reachable or not (up to 1.3 m away, beyond its 0.85 m reach: the arm
  stretches into its singular configuration).

Each prints what the README's reliability section records: cycles, failed
cycles, non-finite torques, the largest torque over its limit, the largest
joint position limit violation, pushes, the lowest CoM height.
    python scripts/long_runs.py [talos|panda ...] [--seconds 60] [--seed 1] [--capacity 2] [--soft-limits 0]
                                [--floor] [--rate-limit 0]
"""
import argparse
import pathlib

import numpy as np

import orca
from orca.scenario import Event, Scenario

ROOT = pathlib.Path(__file__).resolve().parent.parent


def talos(seconds, rng, args):
    scenario = Scenario.from_file(ROOT / "examples" / "talos_balance.yaml")
    scenario.trajectories = []  # standing still
    scenario.duration = seconds
    scenario.events = []
    t = 1.0
    while t < seconds - 1.0:
        angle = rng.uniform(0.0, 2.0 * np.pi)
        force = rng.uniform(0.3, 1.0) * args.max_push * np.array([np.cos(angle), np.sin(angle), 0.0])
        scenario.events.append(Event(t, [], [], "torso_2_link", force, 0.1))
        t += rng.uniform(1.0, 2.0)
    return scenario


def panda(seconds, rng, args):
    scenario = Scenario.from_file(ROOT / "examples" / "panda_reach.yaml")
    scenario.trajectories = []
    scenario.events = []
    scenario.duration = seconds
    # No floor: the arm's links would strike it on the way to low targets,
    # impacts the controller does not model (with the floor, their impulses
    # push joints past their limits by up to 0.1 rad; --floor shows it).
    scenario.floor = args.floor
    # Every limit: the scenario's torque and acceleration limits, and here
    # the viable position and velocity limits too (soft with --soft-limits).
    for limit in (orca.constraint.JointPositionLimitConstraint("position_limits"),
                  orca.constraint.JointVelocityLimitConstraint("velocity_limits")):
        limit.setMaximumAcceleration(args.capacity)
        if args.soft_limits > 0.0:
            limit.makeSoft(args.soft_limits)
        scenario.controller.addConstraint(limit)
    if args.rate_limit > 0.0:
        ndof = scenario.robot.getNrOfDegreesOfFreedom()
        scenario.controller.setTorqueRateLimit(np.full(ndof, args.rate_limit))
        rate = scenario.controller.getConstraint("TorqueRateLimit")
        if args.soft_rate_limit > 0.0:
            rate.makeSoft(args.soft_rate_limit)
        elif args.soft_rate_limit < 0.0:
            rate.makeHard()
    servo = scenario.controller.getTask("hand").servoController()
    targets = []

    def new_target(t, dt):
        if targets and t < targets[-1][0] + 1.5:
            return
        direction = rng.normal(size=3)
        direction /= np.linalg.norm(direction)
        distance = rng.uniform(0.2, 1.3)
        pose = np.eye(4)
        pose[:3, :3] = np.linalg.qr(rng.normal(size=(3, 3)))[0] * np.array([1.0, 1.0, 1.0])
        if np.linalg.det(pose[:3, :3]) < 0:
            pose[:3, 0] *= -1.0
        pose[:3, 3] = np.array([0.0, 0.0, 0.33]) + distance * direction
        servo.setDesiredPose(pose)
        targets.append((t, pose))

    scenario.controller.onUpdateBeginCallback(new_target)
    return scenario, targets


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("runs", nargs="*", default=["talos", "panda"])
    parser.add_argument("--seconds", type=float, default=60.0)
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--max-push", type=float, default=80.0, help="N, on the torso for 0.1 s")
    parser.add_argument("--capacity", type=float, default=2.0,
                        help="rad/s^2, the Panda's braking capacity for its viable position and velocity limits")
    parser.add_argument("--floor", action="store_true", help="the Panda's run with the floor (its links strike it)")
    parser.add_argument("--rate-limit", type=float, default=0.0,
                        help="N.m/s, a torque rate limit on the Panda's command (0: none; libfranka's is 1000)")
    parser.add_argument("--soft-rate-limit", type=float, default=0.0,
                        help="the QP's rate limit soft with this weight, or hard if < 0 (default: the "
                             "controller's, soft at 1e4)")
    parser.add_argument("--soft-limits", type=float, default=0.0,
                        help="makes the Panda's position and velocity limits soft with this weight (0: hard)")
    args = parser.parse_args()
    for name in args.runs:
        rng = np.random.default_rng(args.seed)
        built = {"talos": talos, "panda": panda}[name](args.seconds, rng, args)
        scenario, targets = built if isinstance(built, tuple) else (built, None)
        result = scenario.run()
        metrics = result.metrics()
        print(f"== {name}: {metrics['cycles']} cycles, {metrics['solve_failures']} failed, "
              f"{int(np.count_nonzero(~np.isfinite(result.torque)))} non-finite torques, "
              f"peak torque {metrics['peak_torque_over_limit']:.3f} of its limit, "
              f"joint limits crossed by at most {metrics['max_joint_position_limit_violation']:.2e} rad, "
              f"largest torque step {metrics['max_torque_step']:.2f} N.m, "
              f"controller {metrics['controller_time_us']['median']:.0f} us median")
        if targets is not None:
            far = sum(np.linalg.norm(p[:3, 3] - [0.0, 0.0, 0.33]) > 0.85 for _, p in targets)
            print(f"   {len(targets)} targets, {far} of them out of reach")
        if "pushes" in metrics:
            print(f"   {len(metrics['pushes'])} pushes of up to {args.max_push:.0f} N for 0.1 s; "
                  f"CoM never lower than {metrics['min_com_height']:.3f} m; "
                  f"feet drift at most {1e3 * max(metrics['contact_drift_max'].values()):.2f} mm")


if __name__ == "__main__":
    main()
