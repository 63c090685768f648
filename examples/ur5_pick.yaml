# A UR5's tool through three Cartesian waypoints, then a lateral push on the
# wrist while it holds the last one.
#   orca sim examples/ur5_pick.yaml --out out/ur5_pick
robot:
  name: ur5
  urdf_url: package://example-robot-data/robots/ur_description/urdf/ur5_robot.urdf
  base_type: fixed
  home_posture: [0.0, -1.57, 1.57, -1.57, -1.57, 0.0]

controller:
  name: ur5_controller
  qp_solver: eiquadprog
  tasks:
    - name: tool
      type: CartesianTask
      servo:
        control_frame: tool0
        kp: 150
        kd: 24
    - name: posture
      type: JointAccelerationTask
      weight: 1.0e-5
      kp: 10
      kd: 6
      desired_position: [0.0, -1.57, 1.57, -1.57, -1.57, 0.0]
    - name: small_torques
      type: RegularisationTask
      control_variable: JointTorque
      weight: 1.0e-7
  constraints:
    - name: torque_limits
      type: JointTorqueLimitConstraint
    - name: acceleration_limits
      type: JointAccelerationLimitConstraint
      min: -10
      max: 10

scenario:
  duration: 8.0
  trajectories:
    - task: tool
      waypoints:
        - {position: [0.45, 0.25, 0.30], orientation: [0.0, 0.7071, -0.7071, 0.0], duration: 1.5, hold: 0.5}
        - {position: [0.30, -0.25, 0.50], orientation: [0.0, 0.7071, -0.7071, 0.0], duration: 1.5, hold: 0.5}
        - {position: [0.50, 0.00, 0.35], orientation: [0.0, 0.7071, -0.7071, 0.0], duration: 1.5, hold: 2.5}
  events:
    - {time: 5.5, push: {body: wrist_3_link, force: [0.0, 30.0, 0.0], duration: 0.1}}
