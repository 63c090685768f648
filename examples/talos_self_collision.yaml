# Talos standing on both feet sends each hand, one after the other, to a
# target on the other side of its body, inside the torso, and back. The self-collision constraint keeps every pair of its links
# with an arm's link (but the adjacent ones and those its SRDF disables) 1 cm
# apart: the arms stop at the torso and slide along it. MuJoCo collides the same pairs: a
# crossing would show as a contact.
#   orca sim examples/talos_self_collision.yaml --out out/talos_self_collision
#   orca sim examples/talos_self_collision.yaml --without self_collision   # the arms go into the torso
robot:
  name: talos
  urdf_url: package://example-robot-data/robots/talos_data/robots/talos_reduced_box.urdf
  base_type: floating
  # half_sitting, from talos_data/srdf/talos.srdf
  home_posture: [0.0, 0.0, -0.4114, 0.8594, -0.448, -0.0017,
                 0.0, 0.0, -0.4114, 0.8594, -0.448, -0.0017,
                 0.0, 0.0068,
                 0.2585, 0.173, -0.0002, -0.5254, 0.0, 0.0, 0.1, 0.0,
                 -0.2585, -0.173, 0.0002, -0.5254, 0.0, 0.0, 0.1, 0.0,
                 0.0, 0.0]

controller:
  name: talos_self_collision
  qp_solver: eiquadprog
  tasks:
    - name: com
      type: CoMTask
      weight: 1.0
      kp: 50
      kd: 14
    - name: torso
      type: CartesianTask
      weight: 0.1
      selection: [0, 0, 0, 1, 1, 1]   # keep the torso upright, let it translate
      servo:
        control_frame: torso_2_link
        kp: 30
        kd: 11
    # Below the CoM: a hand the constraint stops must not pull the robot over.
    - name: left_hand
      type: CartesianTask
      weight: 0.1
      selection: [1, 1, 1, 0, 0, 0]   # the hand's position
      servo:
        control_frame: gripper_left_base_link
        kp: 30
        kd: 11
    - name: right_hand
      type: CartesianTask
      weight: 0.1
      selection: [1, 1, 1, 0, 0, 0]
      servo:
        control_frame: gripper_right_base_link
        kp: 30
        kd: 11
    - name: momentum
      type: AngularMomentumTask
      weight: 1.0e-3
      kp: 5
    - name: posture
      type: JointAccelerationTask
      weight: 1.0e-2
      kp: 20
      kd: 9
      desired_position: [0.0, 0.0, -0.4114, 0.8594, -0.448, -0.0017,
                         0.0, 0.0, -0.4114, 0.8594, -0.448, -0.0017,
                         0.0, 0.0068,
                         0.2585, 0.173, -0.0002, -0.5254, 0.0, 0.0, 0.1, 0.0,
                         -0.2585, -0.173, 0.0002, -0.5254, 0.0, 0.0, 0.1, 0.0,
                         0.0, 0.0]
    - name: contact_forces
      type: RegularisationTask
      control_variable: ExternalWrenches
      # Small: the forces must be free to move from one foot to the other.
      weight: 1.0e-7
  constraints:
    - name: self_collision
      type: SelfCollisionConstraint
      srdf: package://example-robot-data/robots/talos_data/srdf/talos.srdf
      # The pairs with an arm's link: the legs, held by the contacts, stand
      # 1.2 cm apart at the hips.
      links: ["arm_*", "wrist_*", "gripper_*"]
      minimum_distance: 0.01
      influence_distance: 0.05
      damping: 0.3
      max_rows: 32
    - name: left_foot
      type: Contact
      contact_frame: left_sole_link
      friction_coeff: 0.8
      number_of_faces: 4
      contact_rectangle: [-0.09, 0.09, -0.05, 0.05]
      normal_force_limits: [5.0, 2000.0]
      ramp_duration: 0.3
    - name: right_foot
      type: Contact
      contact_frame: right_sole_link
      friction_coeff: 0.8
      number_of_faces: 4
      contact_rectangle: [-0.09, 0.09, -0.05, 0.05]
      normal_force_limits: [5.0, 2000.0]
      ramp_duration: 0.3
    - name: torque_limits
      type: JointTorqueLimitConstraint
    - name: position_limits
      type: JointPositionLimitConstraint
      max_acceleration: 20
    - name: velocity_limits
      type: JointVelocityLimitConstraint
      max_acceleration: 20

scenario:
  duration: 9.0
  initial_base_pose: {position: [0.0, 0.0, 1.0223], orientation: [1.0, 0.0, 0.0, 0.0]}
  trajectories:
    # Positions in the world: the torso spans about x -0.1..0.15, y -0.15..0.15
    # at these heights; each target is inside it, on the other hand's side.
    - task: left_hand
      start: 0.5
      waypoints:
        - {position: [0.1, -0.15, 1.0], duration: 2.0, hold: 1.0}
        - {offset: [0.0, 0.0, 0.0], duration: 1.5, hold: 4.0}
    - task: right_hand
      start: 4.5
      waypoints:
        - {position: [0.1, 0.15, 1.0], duration: 2.0, hold: 1.0}
        - {offset: [0.0, 0.0, 0.0], duration: 1.5, hold: 0.0}
