"""Affine functions of the optimisation vector (WeightedEuclidianNormFunction,
ConstraintFunction), the SE(3) error helpers (log3, poseError) and the
rotation of a quaternion (quaternion_matrix)."""

import numpy as np

from ._orca.math import *  # noqa: F401,F403


def quaternion_matrix(wxyz):
    """The rotation matrix of a quaternion [w, x, y, z] (normalised first)."""
    w, x, y, z = np.asarray(wxyz, dtype=float) / np.linalg.norm(wxyz)
    return np.array([
        [1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
        [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
        [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)],
    ])
