"""Walking: footstep plans, the walk's schedule, the DCM CoM pattern, swing trajectories."""

from ._orca.locomotion import *  # noqa: F401,F403
