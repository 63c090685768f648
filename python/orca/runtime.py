"""The real-time loop (RealTimeLoop, LoopReport), the robot interface a user
implements for their robot (RobotInterface), a simulated robot (SimulatedRobot)
and the per-cycle log (CycleRecorder)."""

from ._orca.runtime import *  # noqa: F401,F403
