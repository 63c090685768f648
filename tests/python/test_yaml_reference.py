"""The YAML reference is generated from the registry's type descriptions:
each of the library's types is loaded from its description's example values,
and the keys its loader asks for must be exactly the ones described."""

import numpy as np
import pytest

from orca.common import ConfigurationDocument, Factory, TypeDescription
from orca.constraint import GenericConstraint
from orca.optim import ControlVariable, Controller, QPSolverImplType, ResolutionStrategy
from orca.robot import BaseType, RobotModel
from orca.task import WrenchTask

TALOS = "package://example-robot-data/robots/talos_data/robots/talos_reduced.urdf"
FACTORY = Factory.instance()


@pytest.fixture(scope="module")
def talos():
    robot = RobotModel("talos")
    robot.loadModelFromFile(TALOS, BaseType.Floating)
    ndof = robot.getNrOfDegreesOfFreedom()
    base = np.eye(4)
    base[2, 3] = 1.0
    robot.setRobotState(base, np.zeros(ndof), np.zeros(6), np.zeros(ndof), np.array([0.0, 0.0, -9.81]))
    return robot


def object_yaml(keys, ndof):
    """One object's map from the keys' examples; 'servo.kp' goes under servo,
    and an example written '[0.0, ...]' stands for one entry per joint."""
    top, nested = [], {}
    for key in keys:
        example = key.example
        if "..." in example:
            example = "[" + ", ".join(["0.0"] * ndof) + "]"
        if "." in key.name:
            parent, child = key.name.split(".", 1)
            nested.setdefault(parent, []).append(f"{child}: {example}")
        else:
            top.append(f"{key.name}: {example}")
    lines = top + [f"{parent}: {{{', '.join(children)}}}" for parent, children in nested.items()]
    return "\n".join(lines) + "\n"


def described_names(keys, parent=""):
    prefix = parent + "." if parent else ""
    names = set()
    for key in keys:
        if not key.name.startswith(prefix):
            continue
        names.add(key.name[len(prefix):].split(".")[0])
    return names


def load(kind, type_name, robot, description, common):
    keys = list(common) + list(description.keys)
    document = ConfigurationDocument.fromString(object_yaml(keys, robot.getNrOfDegreesOfFreedom()))
    node = document.root()
    controller = Controller("c", robot, ResolutionStrategy.OneLevelWeighted, QPSolverImplType.eiquadprog)
    if kind == "task":
        obj = FACTORY.createTask(type_name, "object", node)
        controller.addTask(obj)
        FACTORY.loadTask(type_name, obj, node)
    else:
        obj = FACTORY.createConstraint(type_name, "object", node)
        if type_name == "LinearizedCoulombConstraint":  # on a wrench another object owns
            controller.addTask(WrenchTask("wrench"))
            obj.setExternalWrenchIndex(0)
        controller.addConstraint(obj)
        FACTORY.loadConstraint(type_name, obj, node)
    document.checkUnknownKeys()
    return document, keys


CASES = [("task", t) for t in FACTORY.getTaskTypes()] + [("constraint", t) for t in FACTORY.getConstraintTypes()]


@pytest.mark.parametrize("kind,type_name", CASES, ids=[t for _, t in CASES])
def test_every_type_reads_exactly_its_described_keys(kind, type_name, talos):
    if kind == "task":
        description, common = FACTORY.getTaskDescription(type_name), Factory.getCommonTaskKeys()
    else:
        description, common = FACTORY.getConstraintDescription(type_name), Factory.getCommonConstraintKeys()
    assert description.summary, f"{type_name} has no description"
    for key in description.keys:
        assert key.meaning and key.example and key.fallback, f"{type_name}.{key.name} is not fully described"

    document, keys = load(kind, type_name, talos, description, common)
    assert document.problems() == [], f"{type_name}: its examples do not load"
    assert set(document.knownKeys("")) == described_names(keys)
    for parent in {k.name.split(".")[0] for k in keys if "." in k.name}:
        assert set(document.knownKeys(parent)) == described_names(keys, parent), f"{type_name}.{parent}"


def test_a_description_left_out_is_caught(talos):
    """The check above fails for a description that misses a key its loader reads."""
    full = FACTORY.getConstraintDescription("LinearizedCoulombConstraint")
    short = TypeDescription(full.summary, [k for k in full.keys if k.name != "margin"])
    document, keys = load("constraint", "LinearizedCoulombConstraint", talos, short,
                          Factory.getCommonConstraintKeys())
    assert "margin" in set(document.knownKeys("")) - described_names(keys)


def test_a_users_type_joins_the_reference_with_its_description():
    import sys
    from pathlib import Path

    sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "scripts" / "docs"))
    import reference

    class Bound(GenericConstraint):
        def __init__(self, name):
            super().__init__(name, ControlVariable.JointTorque)

    FACTORY.registerConstraint(
        "DocumentedBound", lambda name, node: Bound(name), None,
        TypeDescription("A bound of the user's.", [TypeDescription.Key("limit", "3.0", "1", "the bound, N.m")]))
    page = reference.yaml_reference()
    assert "### DocumentedBound" in page and "the bound, N.m" in page
    for type_name in FACTORY.getTaskTypes() + FACTORY.getConstraintTypes():
        assert f"### {type_name}" in page
