# A Unitree Go1 on three legs at a time: its centre of mass moves over the
# centroid of the triangle the other three feet make (7 cm inside each edge),
# one foot's contact is released (its force ramped to zero over 0.2 s), the
# foot lifted by 5 cm along a min-jerk reference, put back, its contact made
# again; then the same for each foot in turn, and the CoM back to the middle.
#   orca sim examples/go1_three_legs.yaml --out out/go1_three_legs
robot:
  name: go1
  urdf_url: package://example-robot-data/robots/go1_description/urdf/go1.urdf
  base_type: floating
  home_posture: [0.0, 0.8, -1.5, 0.0, 0.8, -1.5, 0.0, 0.8, -1.5, 0.0, 0.8, -1.5]

controller:
  name: go1_controller
  qp_solver: eiquadprog
  tasks:
    - name: com
      type: CoMTask
      weight: 1.0
      kp: 60
      kd: 15
    - name: trunk
      type: CartesianTask
      weight: 10.0
      selection: [0, 0, 1, 1, 1, 1]   # the trunk level at its height; the CoM task moves it in x, y
      servo:
        control_frame: trunk
        kp: 150
        kd: 25
    - name: FL_swing
      type: CartesianTask
      weight: 1.0
      selection: [1, 1, 1, 0, 0, 0]   # the foot's position; a ball's orientation is free
      ramp_duration: 0.2
      servo:
        control_frame: FL_foot
        kp: 150
        kd: 25
    - name: FR_swing
      type: CartesianTask
      weight: 1.0
      selection: [1, 1, 1, 0, 0, 0]   # the foot's position; a ball's orientation is free
      ramp_duration: 0.2
      servo:
        control_frame: FR_foot
        kp: 150
        kd: 25
    - name: RL_swing
      type: CartesianTask
      weight: 1.0
      selection: [1, 1, 1, 0, 0, 0]   # the foot's position; a ball's orientation is free
      ramp_duration: 0.2
      servo:
        control_frame: RL_foot
        kp: 150
        kd: 25
    - name: RR_swing
      type: CartesianTask
      weight: 1.0
      selection: [1, 1, 1, 0, 0, 0]   # the foot's position; a ball's orientation is free
      ramp_duration: 0.2
      servo:
        control_frame: RR_foot
        kp: 150
        kd: 25
    - name: posture
      type: JointAccelerationTask
      weight: 1.0e-3
      kp: 20
      kd: 9
      desired_position: [0.0, 0.8, -1.5, 0.0, 0.8, -1.5, 0.0, 0.8, -1.5, 0.0, 0.8, -1.5]
    - name: contact_forces
      type: RegularisationTask
      control_variable: ExternalWrenches
      weight: 1.0e-5
  constraints:
    - {name: FL_foot, type: PointContact, contact_frame: FL_foot, friction_coeff: 0.8, number_of_faces: 6,
       normal_force_limits: [2.0, 300.0], foot_radius: 0.02, ramp_duration: 0.2}
    - {name: FR_foot, type: PointContact, contact_frame: FR_foot, friction_coeff: 0.8, number_of_faces: 6,
       normal_force_limits: [2.0, 300.0], foot_radius: 0.02, ramp_duration: 0.2}
    - {name: RL_foot, type: PointContact, contact_frame: RL_foot, friction_coeff: 0.8, number_of_faces: 6,
       normal_force_limits: [2.0, 300.0], foot_radius: 0.02, ramp_duration: 0.2}
    - {name: RR_foot, type: PointContact, contact_frame: RR_foot, friction_coeff: 0.8, number_of_faces: 6,
       normal_force_limits: [2.0, 300.0], foot_radius: 0.02, ramp_duration: 0.2}
    - name: torque_limits
      type: JointTorqueLimitConstraint
    - name: position_limits
      type: JointPositionLimitConstraint
      max_acceleration: 50
    - name: velocity_limits
      type: JointVelocityLimitConstraint
      max_acceleration: 50

scenario:
  duration: 18.0
  # The feet's sphere centres 2 cm above the floor: their bottoms on it.
  initial_base_pose: {position: [0.0, 0.0, 0.3313], orientation: [1.0, 0.0, 0.0, 0.0]}
  trajectories:
    - task: com
      start: 0.5
      waypoints:   # offsets from the CoM's start, the feet's centroid without the lifted one
        - {offset: [-0.0765, -0.043, 0.0], duration: 1.0, hold: 3.0}   # inside the triangle without FL
        - {offset: [-0.0765, 0.041, 0.0], duration: 1.0, hold: 3.0}   # inside the triangle without FR
        - {offset: [0.049, -0.043, 0.0], duration: 1.0, hold: 3.0}   # inside the triangle without RL
        - {offset: [0.049, 0.041, 0.0], duration: 1.0, hold: 3.0}   # inside the triangle without RR
        - {offset: [0.0, 0.0, 0.0], duration: 1.0, hold: 0.5}
    - task: FL_swing
      start: 2.0
      waypoints:
        - {offset: [0.0, 0.0, 0.05], duration: 0.6, hold: 0.3}
        - {offset: [0.0, 0.0, 0.0], duration: 0.6, hold: 0.2}
    - task: FR_swing
      start: 6.0
      waypoints:
        - {offset: [0.0, 0.0, 0.05], duration: 0.6, hold: 0.3}
        - {offset: [0.0, 0.0, 0.0], duration: 0.6, hold: 0.2}
    - task: RL_swing
      start: 10.0
      waypoints:
        - {offset: [0.0, 0.0, 0.05], duration: 0.6, hold: 0.3}
        - {offset: [0.0, 0.0, 0.0], duration: 0.6, hold: 0.2}
    - task: RR_swing
      start: 14.0
      waypoints:
        - {offset: [0.0, 0.0, 0.05], duration: 0.6, hold: 0.3}
        - {offset: [0.0, 0.0, 0.0], duration: 0.6, hold: 0.2}
  events:
    - {time: 1.7, deactivate: [FL_foot], activate: [FL_swing]}
    - {time: 3.7, activate: [FL_foot], deactivate: [FL_swing]}
    - {time: 5.7, deactivate: [FR_foot], activate: [FR_swing]}
    - {time: 7.7, activate: [FR_foot], deactivate: [FR_swing]}
    - {time: 9.7, deactivate: [RL_foot], activate: [RL_swing]}
    - {time: 11.7, activate: [RL_foot], deactivate: [RL_swing]}
    - {time: 13.7, deactivate: [RR_foot], activate: [RR_swing]}
    - {time: 15.7, activate: [RR_foot], deactivate: [RR_swing]}
