"""Fixtures shared by the Python tests."""

from pathlib import Path

import pytest


@pytest.fixture(scope="module")
def reference():
    """The same Panda loaded by Pinocchio's own Python bindings (its finger joint 2 follows joint 1)."""
    import cmeel
    import pinocchio

    robots = Path(cmeel.__file__).resolve().parent.parent / "cmeel.prefix/share/example-robot-data/robots"
    model = pinocchio.buildModelFromUrdf(str(robots / "panda_description/urdf/panda.urdf"), mimic=True)
    return model, model.createData()
