# A Panda's hand sent to targets behind a box: the obstacle avoidance
# constraint keeps every link 2 cm from it, so that the hand stops at the
# box, slides along it and goes over it where the arm can. MuJoCo has the
# same box: a crossing would show as a contact.
#   orca sim examples/panda_obstacle.yaml --out out/panda_obstacle
#   orca sim examples/panda_obstacle.yaml --without box_avoidance   # the hand goes through
robot:
  name: panda
  urdf_url: package://example-robot-data/robots/panda_description/urdf/panda.urdf
  base_type: fixed
  home_posture: [0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785, 0.02]

controller:
  name: panda_controller
  resolution_strategy: OneLevelWeighted
  qp_solver: eiquadprog
  tasks:
    - name: hand
      type: CartesianTask
      servo:
        control_frame: panda_hand
        kp: 100
        kd: 20
    - name: posture
      type: JointAccelerationTask
      weight: 1.0e-4
      kp: 25
      kd: 10
      desired_position: [0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785, 0.02]
  constraints:
    - name: box_avoidance
      type: ObstacleAvoidanceConstraint
      obstacles:
        # A wall in front of the robot, 10 cm thick and 45 cm high.
        - {name: box, shape: box, size: [0.1, 0.5, 0.45], pose: {position: [0.55, 0.0, 0.225]}}
      minimum_distance: 0.02
      influence_distance: 0.1
      damping: 0.5
    - name: torque_limits
      type: JointTorqueLimitConstraint
    - name: acceleration_limits
      type: JointAccelerationLimitConstraint
      min: -15
      max: 15
    - name: position_limits
      type: JointPositionLimitConstraint

scenario:
  duration: 8.0
  controller_period: 0.001
  simulation_timestep: 0.001
  trajectories:
    - task: hand
      # Positions in the world, the hand pointing down.
      waypoints:
        - {position: [0.68, 0.0, 0.30], orientation: [0.0, 1.0, 0.0, 0.0], duration: 1.5, hold: 1.0}   # behind the wall
        - {position: [0.68, -0.15, 0.62], orientation: [0.0, 1.0, 0.0, 0.0], duration: 1.5, hold: 0.5}  # over it
        - {position: [0.68, 0.10, 0.35], orientation: [0.0, 1.0, 0.0, 0.0], duration: 1.5, hold: 1.5}   # down behind it
