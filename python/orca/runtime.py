"""The real-time loop (RealTimeLoop, LoopReport), the robot interface a user
implements for their robot (RobotInterface) and a simulated robot (SimulatedRobot)."""

from ._orca.runtime import *  # noqa: F401,F403
