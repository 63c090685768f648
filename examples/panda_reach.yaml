# A Panda's hand through four Cartesian waypoints (min-jerk segments), with a
# posture task in the arm's null space, torque and acceleration limits.
#   orca sim examples/panda_reach.yaml --out out/panda_reach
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
        kp: 200
        kd: 28
    - name: posture
      type: JointAccelerationTask
      weight: 1.0e-4
      kp: 25
      kd: 10
      desired_position: [0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785, 0.02]
  constraints:
    - name: torque_limits
      type: JointTorqueLimitConstraint
    - name: acceleration_limits
      type: JointAccelerationLimitConstraint
      min: -15
      max: 15

scenario:
  duration: 9.0
  controller_period: 0.001
  simulation_timestep: 0.001
  trajectories:
    - task: hand
      # Positions in the world (the servo has no base frame), the hand pointing
      # down (orientation [qw, qx, qy, qz] = [0, 1, 0, 0]) or turned about z.
      waypoints:
        - {position: [0.45, 0.20, 0.45], orientation: [0.0, 1.0, 0.0, 0.0], duration: 1.5, hold: 0.5}
        - {position: [0.55, -0.15, 0.35], orientation: [0.0, 0.9962, -0.0872, 0.0], duration: 1.5, hold: 0.5}
        - {position: [0.35, -0.25, 0.60], orientation: [0.0, 0.9848, 0.1736, 0.0], duration: 1.5, hold: 0.5}
        - {position: [0.30, 0.00, 0.50], orientation: [0.0, 1.0, 0.0, 0.0], duration: 1.5, hold: 1.5}
