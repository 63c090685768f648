"""Tasks: weighted euclidean distances w * ||E x + f||^2 on the QP variables.

GenericTask can be subclassed in Python (onResize, onUpdateAffineFunction);
RegularisationTask(name, variable) builds the C++ RegularisationTask<variable>.
"""

from ._orca.task import *  # noqa: F401,F403
