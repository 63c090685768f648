"""Reference generators: min-jerk trajectories for vectors and poses."""

from ._orca.trajectory import *  # noqa: F401,F403
