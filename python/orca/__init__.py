"""ORCA: a whole-body reactive controller for robots.

Each control cycle ORCA takes the robot's measured state and returns the joint
torques that best achieve a set of weighted tasks while respecting the robot's
dynamics and limits, by solving a quadratic program.

The submodules mirror the C++ namespaces: orca.math, orca.robot, orca.optim,
orca.task, orca.constraint, orca.common (e.g. orca.task.CartesianTask is
orca::task::CartesianTask).
"""

from ._orca import __version__
# Plain modules re-exporting the extension's submodules, so that both
# `orca.task.CartesianTask` and `from orca.task import CartesianTask` work.
from . import common, constraint, math, optim, robot, task, trajectory

__all__ = ["__version__", "common", "constraint", "math", "optim", "robot", "task", "trajectory"]
