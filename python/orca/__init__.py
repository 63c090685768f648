"""ORCA: a whole-body reactive controller for robots.

Each control cycle ORCA takes the robot's measured state and returns the joint
torques that best achieve a set of weighted tasks while respecting the robot's
dynamics and limits, by solving a quadratic program.

The submodules mirror the C++ namespaces: orca.math, orca.robot, orca.optim,
orca.task, orca.constraint, orca.common (e.g. orca.task.CartesianTask is
orca::task::CartesianTask).
"""

import os as _os

# Offscreen rendering (orca sim --video) on a machine without a display goes
# through OSMesa (Debian's libosmesa6). MuJoCo chooses its GL backend when it
# is first imported, so this must be set before: import orca before mujoco.
if "MUJOCO_GL" not in _os.environ and not _os.environ.get("DISPLAY"):
    _os.environ["MUJOCO_GL"] = "osmesa"

from ._orca import __version__  # noqa: E402
# Plain modules re-exporting the extension's submodules, so that both
# `orca.task.CartesianTask` and `from orca.task import CartesianTask` work.
from . import common, constraint, locomotion, math, optim, robot, runtime, task, trajectory  # noqa: E402

__all__ = ["__version__", "common", "constraint", "locomotion", "math", "optim", "robot", "runtime", "task",
           "trajectory"]
