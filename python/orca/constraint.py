"""Constraints: lb <= C x <= ub on the QP variables.

GenericConstraint can be subclassed in Python (onResize,
onUpdateConstraintFunction).
"""

from ._orca.constraint import *  # noqa: F401,F403
