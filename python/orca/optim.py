"""The optimisation vector's layout (ControlVariable, ControlVariableMapping),
the QP (Problem, QPSolver) and the whole-body Controller."""

from ._orca.optim import *  # noqa: F401,F403
