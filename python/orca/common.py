"""What tasks and constraints share (TaskBase, TaskState) and the servo
controllers (PIDController, CartesianAccelerationPID)."""

from ._orca.common import *  # noqa: F401,F403
