"""Robot models: URDF loading, state, kinematics and dynamics (RobotModel,
BaseType) and package:// lookup (resolvePackageUri, packageSearchRoots)."""

from ._orca.robot import *  # noqa: F401,F403
