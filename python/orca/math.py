"""Affine functions of the optimisation vector (WeightedEuclidianNormFunction,
ConstraintFunction) and the SE(3) error helpers (log3, poseError)."""

from ._orca.math import *  # noqa: F401,F403
