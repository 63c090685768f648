"""The panda_reach scenario of bench/bench_controller.cc, for both sides of
bench/python/peers.py (orca in the driver, PlaCo in its worker): its
constants, its moving target, and the simulation of the commanded torques.

Only numpy and Pinocchio are used here, which both environments have (orca's
Pinocchio 4 in the driver, PlaCo's pinned Pinocchio 3.8 in the worker).
"""

import os
import tempfile

import numpy as np
import pinocchio

HAND = "panda_hand"
# The arm's home posture, the two fingers 2 cm open.
HOME = np.array([0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785, 0.02, 0.02])

# The controller of examples/cpp/PandaReachScenario.h.
HAND_KP, HAND_KD, HAND_WEIGHT = 100.0, 20.0, 1.0
POSTURE_KP, POSTURE_KD, POSTURE_WEIGHT = 25.0, 10.0, 1e-4
# Joint acceleration limit, and the braking capacity the position limits assume.
MAX_ACCELERATION = 20.0

CIRCLE_RADIUS = 0.1  # m, the target goes round at 1 rad/s


def independent_fingers_urdf(panda_urdf_path):
    """A copy of the Panda's description without its <mimic> tag (the second
    finger a joint of its own), as bench_controller.cc gives TSID and orca:
    PlaCo, like TSID, ignores <mimic>, so both sides get this 9-dof Panda."""
    with open(panda_urdf_path) as f:
        text = f.read()
    start = text.find("<mimic")
    end = text.find("/>", start) + 2
    # Its meshes are named by package:// URIs, which resolve from anywhere.
    handle, path = tempfile.mkstemp(prefix="orca_peers_panda_", suffix=".urdf")
    with os.fdopen(handle, "w") as f:
        f.write(text[:start] + text[end:])
    return path


def hand_target(start_pose, t):
    """The hand's target at time t: the start pose moved along a 10 cm circle."""
    target = start_pose.copy()
    target[:3, 3] += CIRCLE_RADIUS * np.array([np.cos(t) - 1.0, np.sin(t), 0.0])
    return target


class PandaSimulation:
    """The fixed-base Panda under the commanded torques, integrated by
    semi-implicit Euler as PandaReachScenario::simulate does. Its forward
    dynamics is Pinocchio's ABA: on this Panda without <mimic> it solves the
    same M ddq = tau - (C + G) as the C++ scenario's CRBA, in one call (a
    lighter Python step between the timed cycles)."""

    def __init__(self, urdf_path):
        self.model = pinocchio.buildModelFromUrdf(urdf_path)
        self.data = self.model.createData()
        self.q = HOME.copy()
        self.v = np.zeros(self.model.nv)

    def step(self, tau, dt):
        ddq = pinocchio.aba(self.model, self.data, self.q, self.v, tau)
        self.v += dt * ddq
        self.q += dt * self.v
