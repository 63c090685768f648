# Generalized priorities on a Panda: the hand's position (level 0) strictly
# above a posture that pulls the arm elsewhere (level 1); at t = 3 s the two
# exchange their priorities smoothly over 1.5 s, and the posture wins.
#   orca sim examples/panda_priorities.yaml --out out/panda_priorities
robot:
  name: panda
  urdf_url: package://example-robot-data/robots/panda_description/urdf/panda.urdf
  base_type: fixed
  home_posture: [0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785, 0.02]

controller:
  name: panda_priorities
  resolution_strategy: Generalized
  qp_solver: eiquadprog
  tasks:
    - name: hand
      type: CartesianTask
      priority_level: 0
      selection: [1, 1, 1, 0, 0, 0]   # position only
      servo:
        control_frame: panda_hand
        kp: 100
        kd: 20
    - name: posture
      type: JointAccelerationTask
      priority_level: 1
      kp: 25
      kd: 10
      # the elbow and the wrist elsewhere: it conflicts with the hand
      desired_position: [0.6, -0.2, 0.4, -1.6, 0.4, 1.2, 0.785, 0.02]
  # By default the levels give the pairwise priorities (1 for hand over
  # posture, 0 the other way); a pair can also be set here:
  task_priorities:
    - {higher: hand, lower: posture, value: 1.0}
  constraints:
    - name: torque_limits
      type: JointTorqueLimitConstraint
    - name: acceleration_limits
      type: JointAccelerationLimitConstraint
      min: -15
      max: 15

scenario:
  duration: 6.0
  controller_period: 0.001
  simulation_timestep: 0.001
  trajectories:
    - task: hand
      waypoints:
        - {position: [0.45, 0.15, 0.45], orientation: [0.0, 1.0, 0.0, 0.0], duration: 1.5, hold: 1.0}
  events:
    - {time: 3.0, exchange_priorities: [hand, posture], duration: 1.5}
