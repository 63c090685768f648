"""ORCA: a whole-body reactive controller for robots.

Each control cycle ORCA takes the robot's measured state and returns the joint
torques that best achieve a set of weighted tasks while respecting the robot's
dynamics and limits, by solving a quadratic program.
"""

from ._orca import __version__, robot

__all__ = ["__version__", "robot"]
