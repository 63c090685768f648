"""Python task and constraint types joining the configuration registry: each
with a creator and a loader, read after the keys every object has."""

import numpy as np
import pytest

import orca
from orca.common import ControllerConfiguration, Factory
from orca.constraint import GenericConstraint
from orca.optim import ControlVariable as CV
from orca.task import GenericTask

PANDA_YAML = """
robot:
  urdf_url: package://example-robot-data/robots/panda_description/urdf/panda.urdf
  home_posture: [0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785, 0.02]
controller:
  tasks:
{tasks}
  constraints:
    - {{name: torque_limits, type: JointTorqueLimitConstraint}}
{constraints}
"""


class PythonSpring(GenericTask):
    """A joint-space spring to the zero posture: E = I, f = k q."""

    def __init__(self, name):
        super().__init__(name, CV.JointAcceleration)
        self.stiffness = 0.0
        self.weight_when_loaded = None

    def onResize(self):
        n = self.getVariableSize()
        self.euclidianNorm().resize(n, n)
        self.euclidianNorm().setE(np.eye(n))

    def onUpdateAffineFunction(self, current_time, dt):
        self.euclidianNorm().setf(self.stiffness * self.robot().getJointPos())


class PythonTorqueBound(GenericConstraint):
    """|tau_j| <= limit, as general rows."""

    def __init__(self, name):
        super().__init__(name, CV.JointTorque)
        self.limit = 0.0

    def onResize(self):
        n = self.getVariableSize()
        self.constraintFunction().resize(n, n)
        self.constraintFunction().setC(np.eye(n))

    def onUpdateConstraintFunction(self, current_time, dt):
        n = self.getVariableSize()
        self.constraintFunction().setLowerBound(-self.limit * np.ones(n))
        self.constraintFunction().setUpperBound(self.limit * np.ones(n))


def load_spring(task, node):
    task.weight_when_loaded = task.getWeight()
    task.stiffness = node.getDouble("stiffness")


def test_a_python_task_type_is_created_then_loaded_after_the_common_keys():
    Factory.instance().registerTask("PythonSpring", lambda name, node: PythonSpring(name), load_spring)
    assert "PythonSpring" in Factory.instance().getTaskTypes()
    yaml = PANDA_YAML.format(
        tasks="    - {name: spring, type: PythonSpring, weight: 0.5, stiffness: 3.5}", constraints=""
    )
    config = ControllerConfiguration.fromString(yaml)
    spring = config.controller.getTask("spring")
    assert isinstance(spring, PythonSpring)
    assert spring.stiffness == 3.5
    assert spring.getWeight() == 0.5
    assert spring.weight_when_loaded == 0.5
    config.controller.activateTasksAndConstraints()
    assert config.controller.update(0.0, 1e-3)
    with pytest.raises(RuntimeError, match=r"controller\.tasks\[0\]\.stiffness: missing"):
        ControllerConfiguration.fromString(yaml.replace(", stiffness: 3.5", ""))
    with pytest.raises(RuntimeError, match=r"controller\.tasks\[0\]\.stiffnes: unknown key"):
        ControllerConfiguration.fromString(yaml.replace("stiffness: 3.5", "stiffness: 3.5, stiffnes: 1"))


def test_a_creator_alone_may_read_the_node():
    def create(name, node):
        task = PythonSpring(name)
        task.stiffness = node.getDouble("stiffness", 2.0)
        return task

    Factory.instance().registerTask("PythonSpringFromCreator", create)
    yaml = PANDA_YAML.format(
        tasks="    - {name: spring, type: PythonSpringFromCreator, stiffness: 4.0, ramp_duration: 0.1}",
        constraints="",
    )
    spring = ControllerConfiguration.fromString(yaml).controller.getTask("spring")
    assert spring.stiffness == 4.0
    assert spring.getRampDuration() == 0.1


def test_a_python_constraint_type_is_loaded_after_the_common_keys():
    def load(constraint, node):
        constraint.limit = node.getDouble("limit")

    Factory.instance().registerConstraint("PythonTorqueBound", lambda name, node: PythonTorqueBound(name), load)
    yaml = PANDA_YAML.format(
        tasks="    - {name: posture, type: JointAccelerationTask, kp: 10}",
        constraints="    - {name: bound, type: PythonTorqueBound, limit: 50.0, soft_weight: 1000}",
    )
    config = ControllerConfiguration.fromString(yaml)
    bound = config.controller.getConstraint("bound")
    assert isinstance(bound, PythonTorqueBound)
    assert bound.limit == 50.0
    assert bound.isSoft() and bound.getSoftWeight() == 1000.0
    config.controller.activateTasksAndConstraints()
    assert config.controller.update(0.0, 1e-3)
