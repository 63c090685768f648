"""orca.common.ControllerConfiguration from Python: YAML controllers with contacts and
the humanoid objects."""

import numpy as np

import orca

TALOS = """
robot:
  urdf_url: package://example-robot-data/robots/talos_data/robots/talos_reduced.urdf
  base_type: floating
"""


def test_contacts_from_yaml_carry_the_weight():
    config = orca.common.ControllerConfiguration.fromString(TALOS + """controller:
  tasks:
    - {name: com, type: CoMTask, kp: 10}
    - {name: posture, type: JointAccelerationTask, weight: 1.0e-3}
    - {name: wrenches, type: RegularisationTask, control_variable: ExternalWrenches, weight: 1.0e-5}
  constraints:
    - {name: left_foot, type: Contact, contact_frame: left_sole_link, friction_coeff: 0.6,
       contact_rectangle: [-0.08, 0.12, -0.05, 0.05], normal_force_limits: [20, 1500]}
    - {name: right_foot, type: Contact, contact_frame: right_sole_link, friction_coeff: 0.6,
       contact_rectangle: [-0.08, 0.12, -0.05, 0.05], normal_force_limits: [20, 1500]}
""")
    robot, controller = config.robot, config.controller
    n = robot.getNrOfDegreesOfFreedom()
    robot.setRobotState(np.eye(4), np.zeros(n), np.zeros(6), np.zeros(n), np.array([0.0, 0.0, -9.81]))
    controller.activateTasksAndConstraints()
    assert controller.update(0.0, 1e-3), controller.getReturnCode()
    left, right = controller.getConstraint("left_foot"), controller.getConstraint("right_foot")
    assert isinstance(left, orca.constraint.Contact)
    weight = robot.getTotalMass() * 9.81
    # The CoM task asks for no acceleration (the posture task slightly pulls):
    # the feet carry the weight.
    np.testing.assert_allclose(left.getWrench()[2] + right.getWrench()[2], weight, rtol=1e-2)
    # The regularised split of a symmetric robot is symmetric.
    np.testing.assert_allclose(left.getWrench()[2], right.getWrench()[2], rtol=1e-3)


def test_the_humanoid_objects_from_yaml_take_their_keys():
    config = orca.common.ControllerConfiguration.fromString(TALOS + """controller:
  tasks:
    - {name: torso, type: CartesianTask, selection: [0, 0, 0, 1, 1, 1], servo: {control_frame: torso_2_link}}
    - {name: momentum, type: AngularMomentumTask, kp: 5, desired_momentum: [0, 0, 0.5]}
    - {name: hand_push, type: WrenchTask, frame: gripper_left_base_link, kp: 0.5,
       desired_wrench: [0, 0, -10, 0, 0, 0]}
  constraints:
    - {name: position_limits, type: JointPositionLimitConstraint, max_acceleration: 15}
    - {name: velocity_limits, type: JointVelocityLimitConstraint, max: 2.0}
    - {name: hand_still, type: ContactExistenceConditionConstraint, contact_frame: gripper_left_base_link,
       existence_damping: 3}
    - {name: left_foot, type: Contact, contact_frame: left_sole_link, friction_coeff: 0.7, number_of_faces: 6,
       cone_orientation: [1, 0, 0, 0], normal_force_limits: [10, 1000], existence_damping: 2, ramp_duration: 0.2}
""")
    controller = config.controller
    n = config.robot.getNrOfDegreesOfFreedom()
    assert list(controller.getTask("torso").getSelection()) == [0, 0, 0, 1, 1, 1]
    assert controller.getTask("momentum").pid().getProportionalGain().tolist() == [5.0] * 3
    push = controller.getTask("hand_push")
    assert push.getFrame() == "gripper_left_base_link" and push.getDesired()[2] == -10.0
    assert np.all(controller.getConstraint("position_limits").getMaximumAcceleration() == 15.0)
    np.testing.assert_array_equal(controller.getConstraint("velocity_limits").getMaxLimit(), np.full(n, 2.0))
    assert controller.getConstraint("hand_still").getContactFrame() == "gripper_left_base_link"
    assert controller.getConstraint("left_foot").getRampDuration() == 0.2
    # Two wrenches in X: the push's and the foot's.
    assert controller.getSolution().size == 2 * (n + 6) + 12


GO1 = """
robot:
  urdf_url: package://example-robot-data/robots/go1_description/urdf/go1.urdf
  base_type: floating
"""


def test_point_contacts_from_yaml_carry_the_weight_with_forces_only():
    feet = ["FR_foot", "FL_foot", "RR_foot", "RL_foot"]
    contacts = "".join(
        f"    - {{name: {foot}, type: PointContact, contact_frame: {foot}, friction_coeff: 0.7, margin: 0.1,\n"
        f"       number_of_faces: 6, normal_force_limits: [2, 150], existence_damping: 1}}\n"
        for foot in feet)
    config = orca.common.ControllerConfiguration.fromString(GO1 + """controller:
  tasks:
    - {name: com, type: CoMTask, kp: 10}
    - {name: posture, type: JointAccelerationTask, weight: 1.0e-3}
    - {name: forces, type: RegularisationTask, control_variable: ExternalWrenches, weight: 1.0e-4}
  constraints:
""" + contacts)
    robot, controller = config.robot, config.controller
    n = robot.getNrOfDegreesOfFreedom()
    standing = np.tile([0.0, 0.8, -1.6], 4)
    robot.setRobotState(np.eye(4), standing, np.zeros(6), np.zeros(n), np.array([0.0, 0.0, -9.81]))
    controller.activateTasksAndConstraints()
    assert controller.update(0.0, 1e-3), controller.getReturnCode()
    weight = robot.getTotalMass() * 9.81
    total = np.zeros(3)
    for foot in feet:
        contact = controller.getConstraint(foot)
        assert isinstance(contact, orca.constraint.PointContact)
        assert isinstance(contact, orca.constraint.FrictionContact)
        force, wrench = contact.getForce(), contact.getWrench()
        np.testing.assert_array_equal(force, wrench[:3])
        assert np.linalg.norm(wrench[3:]) < 1e-9, "a point contact pushed a torque"
        # Inside the cone of 0.7 - 0.1 about the world's vertical, within the normal bounds.
        assert 2.0 - 1e-9 <= force[2] <= 150.0 + 1e-9
        assert np.linalg.norm(force[:2]) <= 0.6 * force[2] + 1e-9
        total += force
    # The CoM task asks for no acceleration: the feet carry the weight.
    np.testing.assert_allclose(total, [0.0, 0.0, weight], atol=1e-2 * weight)
