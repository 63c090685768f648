# A Unitree Go1's static crawl: twelve steps of 9 cm, three of each foot in
# the order rear left, front left, rear right, front right. Before each
# step the centre of mass moves over the centroid of the triangle the three
# other feet make; the foot's contact is released, the foot swings 9 cm
# forward over a 5 cm arc (two min-jerk halves), and the contact is made
# again. The trunk, carried by the CoM task, goes 27 cm forward.
#   orca sim examples/go1_crawl.yaml --out out/go1_crawl
# The references below are written out step by step: each CoM offset is the
# centroid of the three supporting feet where they stand at that step.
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
      ramp_duration: 0.1
      servo:
        control_frame: FL_foot
        kp: 200
        kd: 28
    - name: FR_swing
      type: CartesianTask
      weight: 1.0
      selection: [1, 1, 1, 0, 0, 0]   # the foot's position; a ball's orientation is free
      ramp_duration: 0.1
      servo:
        control_frame: FR_foot
        kp: 200
        kd: 28
    - name: RL_swing
      type: CartesianTask
      weight: 1.0
      selection: [1, 1, 1, 0, 0, 0]   # the foot's position; a ball's orientation is free
      ramp_duration: 0.1
      servo:
        control_frame: RL_foot
        kp: 200
        kd: 28
    - name: RR_swing
      type: CartesianTask
      weight: 1.0
      selection: [1, 1, 1, 0, 0, 0]   # the foot's position; a ball's orientation is free
      ramp_duration: 0.1
      servo:
        control_frame: RR_foot
        kp: 200
        kd: 28
    - name: posture
      type: JointAccelerationTask
      weight: 1.0e-4
      kp: 10
      kd: 6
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
  duration: 26.0
  # The feet's sphere centres 2 cm above the floor: their bottoms on it.
  initial_base_pose: {position: [0.0, 0.0, 0.3313], orientation: [1.0, 0.0, 0.0, 0.0]}
  trajectories:
    - task: com
      start: 0.5
      waypoints:   # offsets from the CoM's start
        - {offset: [0.0489, -0.0431, 0.0], duration: 0.8, hold: 1.2}   # step 1: RL lifts
        - {offset: [-0.0465, -0.0431, 0.0], duration: 0.8, hold: 1.2}   # step 2: FL lifts
        - {offset: [0.1089, 0.0415, 0.0], duration: 0.8, hold: 1.2}   # step 3: RR lifts
        - {offset: [0.0135, 0.0415, 0.0], duration: 0.8, hold: 1.2}   # step 4: FR lifts
        - {offset: [0.1389, -0.0431, 0.0], duration: 0.8, hold: 1.2}   # step 5: RL lifts
        - {offset: [0.0435, -0.0431, 0.0], duration: 0.8, hold: 1.2}   # step 6: FL lifts
        - {offset: [0.1989, 0.0415, 0.0], duration: 0.8, hold: 1.2}   # step 7: RR lifts
        - {offset: [0.1035, 0.0415, 0.0], duration: 0.8, hold: 1.2}   # step 8: FR lifts
        - {offset: [0.2289, -0.0431, 0.0], duration: 0.8, hold: 1.2}   # step 9: RL lifts
        - {offset: [0.1335, -0.0431, 0.0], duration: 0.8, hold: 1.2}   # step 10: FL lifts
        - {offset: [0.2889, 0.0415, 0.0], duration: 0.8, hold: 1.2}   # step 11: RR lifts
        - {offset: [0.1935, 0.0415, 0.0], duration: 0.8, hold: 1.2}   # step 12: FR lifts
        - {offset: [0.2562, -0.0008, 0.0], duration: 1.0, hold: 0.5}   # over the four feet
    - task: FL_swing
      start: 3.5
      waypoints:   # up and forward, then down and forward: two min-jerk halves of an arc
        - {offset: [0.045, 0.0, 0.05], duration: 0.35}
        - {offset: [0.090, 0.0, 0.0], duration: 0.35, hold: 7.3}
        - {offset: [0.135, 0.0, 0.05], duration: 0.35}
        - {offset: [0.180, 0.0, 0.0], duration: 0.35, hold: 7.3}
        - {offset: [0.225, 0.0, 0.05], duration: 0.35}
        - {offset: [0.270, 0.0, 0.0], duration: 0.35, hold: 0.3}
    - task: FR_swing
      start: 7.5
      waypoints:   # up and forward, then down and forward: two min-jerk halves of an arc
        - {offset: [0.045, 0.0, 0.05], duration: 0.35}
        - {offset: [0.090, 0.0, 0.0], duration: 0.35, hold: 7.3}
        - {offset: [0.135, 0.0, 0.05], duration: 0.35}
        - {offset: [0.180, 0.0, 0.0], duration: 0.35, hold: 7.3}
        - {offset: [0.225, 0.0, 0.05], duration: 0.35}
        - {offset: [0.270, 0.0, 0.0], duration: 0.35, hold: 0.3}
    - task: RL_swing
      start: 1.5
      waypoints:   # up and forward, then down and forward: two min-jerk halves of an arc
        - {offset: [0.045, 0.0, 0.05], duration: 0.35}
        - {offset: [0.090, 0.0, 0.0], duration: 0.35, hold: 7.3}
        - {offset: [0.135, 0.0, 0.05], duration: 0.35}
        - {offset: [0.180, 0.0, 0.0], duration: 0.35, hold: 7.3}
        - {offset: [0.225, 0.0, 0.05], duration: 0.35}
        - {offset: [0.270, 0.0, 0.0], duration: 0.35, hold: 0.3}
    - task: RR_swing
      start: 5.5
      waypoints:   # up and forward, then down and forward: two min-jerk halves of an arc
        - {offset: [0.045, 0.0, 0.05], duration: 0.35}
        - {offset: [0.090, 0.0, 0.0], duration: 0.35, hold: 7.3}
        - {offset: [0.135, 0.0, 0.05], duration: 0.35}
        - {offset: [0.180, 0.0, 0.0], duration: 0.35, hold: 7.3}
        - {offset: [0.225, 0.0, 0.05], duration: 0.35}
        - {offset: [0.270, 0.0, 0.0], duration: 0.35, hold: 0.3}
  events:
    - {time: 1.3, deactivate: [RL_foot], activate: [RL_swing]}
    - {time: 2.2, activate: [RL_foot], deactivate: [RL_swing]}
    - {time: 3.3, deactivate: [FL_foot], activate: [FL_swing]}
    - {time: 4.2, activate: [FL_foot], deactivate: [FL_swing]}
    - {time: 5.3, deactivate: [RR_foot], activate: [RR_swing]}
    - {time: 6.2, activate: [RR_foot], deactivate: [RR_swing]}
    - {time: 7.3, deactivate: [FR_foot], activate: [FR_swing]}
    - {time: 8.2, activate: [FR_foot], deactivate: [FR_swing]}
    - {time: 9.3, deactivate: [RL_foot], activate: [RL_swing]}
    - {time: 10.2, activate: [RL_foot], deactivate: [RL_swing]}
    - {time: 11.3, deactivate: [FL_foot], activate: [FL_swing]}
    - {time: 12.2, activate: [FL_foot], deactivate: [FL_swing]}
    - {time: 13.3, deactivate: [RR_foot], activate: [RR_swing]}
    - {time: 14.2, activate: [RR_foot], deactivate: [RR_swing]}
    - {time: 15.3, deactivate: [FR_foot], activate: [FR_swing]}
    - {time: 16.2, activate: [FR_foot], deactivate: [FR_swing]}
    - {time: 17.3, deactivate: [RL_foot], activate: [RL_swing]}
    - {time: 18.2, activate: [RL_foot], deactivate: [RL_swing]}
    - {time: 19.3, deactivate: [FL_foot], activate: [FL_swing]}
    - {time: 20.2, activate: [FL_foot], deactivate: [FL_swing]}
    - {time: 21.3, deactivate: [RR_foot], activate: [RR_swing]}
    - {time: 22.2, activate: [RR_foot], deactivate: [RR_swing]}
    - {time: 23.3, deactivate: [FR_foot], activate: [FR_swing]}
    - {time: 24.2, activate: [FR_foot], deactivate: [FR_swing]}
