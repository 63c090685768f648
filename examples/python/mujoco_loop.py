"""Stepping an ORCA controller against MuJoCo by hand, without a scenario file.

    python examples/python/mujoco_loop.py [--duration 3]
"""

import argparse

import numpy as np
from panda_controller import HOME, build_panda_controller

from orca.math import poseError
from orca.mujoco_bridge import MujocoSimulation


def main(duration=3.0, dt=0.001):
    robot, controller = build_panda_controller()
    sim = MujocoSimulation(robot.getUrdfUrl(), robot.getJointNames(), timestep=dt)
    sim.set_state(HOME)
    sim.send_state_to(robot)
    target = robot.getTransform("panda_hand")
    target[:3, 3] += [0.1, 0.15, -0.1]
    controller.getTask("hand").servoController().setDesired(target, np.zeros(6), np.zeros(6))
    controller.activateTasksAndConstraints()
    for k in range(int(duration / dt)):
        sim.send_state_to(robot)  # measured state in
        if not controller.update(k * dt, dt):
            print("solver failed:", controller.getReturnCode())
        sim.step(controller.getJointTorqueCommand(), dt)  # torque out
        if k % 500 == 0:
            error = poseError(target, robot.getTransform("panda_hand"))
            print(f"t = {k * dt:5.2f} s   hand error {1e3 * np.linalg.norm(error[:3]):8.3f} mm")
    error = poseError(target, robot.getTransform("panda_hand"))
    print(f"final hand error {1e3 * np.linalg.norm(error[:3]):.3f} mm")
    return np.linalg.norm(error[:3])


if __name__ == "__main__":
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--duration", type=float, default=3.0)
    main(parser.parse_args().duration)
