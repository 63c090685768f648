# Talos on one leg: it moves its centre of mass over the right foot,
# releases the left foot's contact (its force ramps to zero), lifts the left
# foot by 5 cm, holds it, puts it back, restores the contact and brings its
# centre of mass back between the feet.
#   orca sim examples/talos_one_leg.yaml --out out/talos_one_leg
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
  name: talos_controller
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
    - name: left_sole
      type: CartesianTask
      weight: 1.0
      ramp_duration: 0.3
      servo:
        control_frame: left_sole_link
        kp: 150
        kd: 25
  constraints:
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
  duration: 11.0
  initial_base_pose: {position: [0.0, 0.0, 1.0223], orientation: [1.0, 0.0, 0.0, 0.0]}
  trajectories:
    - task: com
      start: 0.5
      waypoints:   # the right sole is 8.6 cm to the right of the CoM
        - {offset: [0.0, -0.086, 0.0], duration: 2.0, hold: 5.5}
        - {offset: [0.0, 0.0, 0.0], duration: 2.0, hold: 1.0}
    - task: left_sole
      start: 3.0
      waypoints:
        - {offset: [0.0, 0.0, 0.05], duration: 1.0, hold: 1.0}
        - {offset: [0.0, 0.0, 0.0], duration: 1.0, hold: 0.5}
  events:
    - {time: 2.7, deactivate: [left_foot], activate: [left_sole]}
    - {time: 6.5, activate: [left_foot], deactivate: [left_sole]}
