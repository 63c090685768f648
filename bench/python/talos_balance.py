"""The talos_balance scenario of bench/bench_controller.cc, for both sides of
bench/python/peers.py: the controller of examples/talos_balance.yaml on a
state that moves, the CoM swaying +-4 cm sideways at 0.25 Hz and the state
following the controller's own accelerations (bench/TalosBalanceBench.h).

Only numpy and Pinocchio are used at run time, which both environments have;
the YAML is read by the driver, which hands the numbers to the worker.
"""

import re

import numpy as np
import pinocchio

BASE_HEIGHT = 1.0223  # m: the soles on the floor, as in the scenario
GRAVITY = np.array([0.0, 0.0, -9.81])
SWAY_AMPLITUDE = 0.04  # m, sideways
SWAY_OMEGA = 2.0 * np.pi * 0.25  # rad/s


def controller_yaml(yaml_path, qp_solver):
    """The scenario file's robot and controller (its `scenario:` part is the
    simulation's), on the backend asked for."""
    with open(yaml_path) as f:
        text = f.read()
    text = text[:text.find("\nscenario:")]
    return re.sub(r"qp_solver: *\w+", f"qp_solver: {qp_solver}", text)


def parameters(yaml_path):
    """The numbers of the scenario's controller that the PlaCo worker needs:
    {'urdf_url', 'home_posture', 'tasks': {name: entry}, 'constraints': {name: entry}}."""
    import yaml  # the driver's environment only

    with open(yaml_path) as f:
        document = yaml.safe_load(f)
    controller = document["controller"]
    return {
        "urdf_url": document["robot"]["urdf_url"],
        "home_posture": document["robot"]["home_posture"],
        "tasks": {task["name"]: task for task in controller["tasks"]},
        "constraints": {constraint["name"]: constraint for constraint in controller["constraints"]},
    }


def com_reference(com_start, t):
    """(position, velocity, acceleration) of the CoM's reference at time t."""
    lateral = np.array([0.0, 1.0, 0.0])
    phase = SWAY_OMEGA * t
    return (com_start + SWAY_AMPLITUDE * np.sin(phase) * lateral,
            SWAY_AMPLITUDE * SWAY_OMEGA * np.cos(phase) * lateral,
            -SWAY_AMPLITUDE * SWAY_OMEGA ** 2 * np.sin(phase) * lateral)


class FloatingBaseState:
    """Talos's configuration and velocity in Pinocchio's convention (the base's
    velocity in its own frame), standing in the home posture at first."""

    def __init__(self, urdf_path, home_posture):
        self.model = pinocchio.buildModelFromUrdf(urdf_path, pinocchio.JointModelFreeFlyer())
        self.q = pinocchio.neutral(self.model)
        self.q[2] = BASE_HEIGHT
        self.q[7:] = home_posture
        self.v = np.zeros(self.model.nv)

    def follow(self, dv, dt):
        """The state after dt of the accelerations dv, integrated on the configuration manifold."""
        self.v += dt * dv
        self.q = pinocchio.integrate(self.model, self.q, dt * self.v)

    def world_aligned(self):
        """(world_H_base, base velocity [linear; angular] in world axes, joint positions, joint velocities)."""
        x, y, z, w = self.q[3:7]
        rotation = pinocchio.Quaternion(w, x, y, z).toRotationMatrix()
        world_H_base = np.eye(4)
        world_H_base[:3, :3] = rotation
        world_H_base[:3, 3] = self.q[:3]
        base_velocity = np.concatenate([rotation @ self.v[:3], rotation @ self.v[3:6]])
        return world_H_base, base_velocity, self.q[7:].copy(), self.v[6:].copy()

