# Talos walks forward, 0.15 m a step, and is given a new target while its
# third step swings: from the next step it walks 6 steps more that turn it
# 90 degrees left (18 degrees a step, the last bringing the feet level).
# The steps started are kept and the CoM pattern continues from the walk's
# state (orca.locomotion.WalkingController.replace, through an event's walk
# key).
#   orca sim examples/talos_walk_replan.yaml --out out/talos_walk_replan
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
  name: talos_walk_replan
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
      # Small, for the forces to move from one foot to the other; large
      # enough to make their split between the feet in double support
      # definite: at 1e-7 it jumped by 12 N.m between the soles on a turning
      # walk's touch-downs (16 N.m at a knee in one cycle), at 1e-4 the
      # weight could no longer move to the stance foot.
      weight: 2.0e-5
    - name: left_sole
      type: CartesianTask
      weight: 1.0
      servo:
        control_frame: left_sole_link
        kp: 300
        kd: 35
    - name: right_sole
      type: CartesianTask
      weight: 1.0
      servo:
        control_frame: right_sole_link
        kp: 300
        kd: 35
  constraints:
    - name: left_foot
      type: Contact
      contact_frame: left_sole_link
      friction_coeff: 0.8
      number_of_faces: 4
      contact_rectangle: [-0.09, 0.09, -0.05, 0.05]
      normal_force_limits: [5.0, 2000.0]
      ramp_duration: 0.1
    - name: right_foot
      type: Contact
      contact_frame: right_sole_link
      friction_coeff: 0.8
      number_of_faces: 4
      contact_rectangle: [-0.09, 0.09, -0.05, 0.05]
      normal_force_limits: [5.0, 2000.0]
      ramp_duration: 0.1
    - name: torque_limits
      type: JointTorqueLimitConstraint
    - name: position_limits
      type: JointPositionLimitConstraint
      max_acceleration: 20
    - name: velocity_limits
      type: JointVelocityLimitConstraint
      max_acceleration: 20

scenario:
  duration: 14.0
  initial_base_pose: {position: [0.0, 0.0, 1.0223], orientation: [1.0, 0.0, 0.0, 0.0]}
  walk:
    start: 0.5
    steps: 10
    length: 0.15
    single_support: 0.8
    double_support: 0.2
    lift: 0.05
    com: com
    feet: [left_sole, right_sole]
    contacts: [left_foot, right_foot]
    torso: torso
  events:
    # 0.6 s into step 2's single support (of 0.8): steps 0 to 2 are kept.
    - {time: 4.1, walk: {steps: 6, length: 0.15, turn: 0.31416}}
