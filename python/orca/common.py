"""What tasks and constraints share (TaskBase, TaskState), the servo
controllers (PIDController, CartesianAccelerationPID) and the YAML
configuration (ConfigurationDocument, ConfigurationNode, the Factory of
types with their TypeDescriptions, ControllerConfiguration)."""

from ._orca.common import *  # noqa: F401,F403
