# A Unitree Go1 standing on its four ball feet (point contacts at the
# centres of its 2 cm collision spheres): the trunk rolls, pitches and yaws
# by 0.25 rad each way and rises and sinks by 5 cm along min-jerk references,
# then it takes a lateral and a frontal push of 0.3 m/s x its mass
# (13.1 kg: 3.94 N.s, 39.4 N for 0.1 s) on the trunk and recovers.
#   orca sim examples/go1_stand.yaml --out out/go1_stand
# The Go1: a common quadruped whose description gives each foot a collision
# sphere, the geometry a point contact models (Go2's feet are meshes).
robot:
  name: go1
  urdf_url: package://example-robot-data/robots/go1_description/urdf/go1.urdf
  base_type: floating
  home_posture: [0.0, 0.8, -1.5, 0.0, 0.8, -1.5, 0.0, 0.8, -1.5, 0.0, 0.8, -1.5]

controller:
  name: go1_controller
  qp_solver: eiquadprog
  tasks:
    - name: trunk
      type: CartesianTask
      weight: 1.0
      servo:
        control_frame: trunk
        kp: 200
        kd: 28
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
  duration: 19.0
  # The feet's sphere centres 2 cm above the floor: their bottoms on it.
  initial_base_pose: {position: [0.0, 0.0, 0.3313], orientation: [1.0, 0.0, 0.0, 0.0]}
  trajectories:
    - task: trunk
      start: 0.5
      waypoints:   # orientations [w, x, y, z] in the world; positions relative to the start
        - {offset: [0, 0, 0], orientation: [0.99219767, 0.12467473, 0, 0], duration: 0.8, hold: 0.2}
        - {offset: [0, 0, 0], orientation: [0.99219767, -0.12467473, 0, 0], duration: 1.2, hold: 0.2}
        - {offset: [0, 0, 0], orientation: [1, 0, 0, 0], duration: 0.8, hold: 0.3}
        - {offset: [0, 0, 0], orientation: [0.99219767, 0, 0.12467473, 0], duration: 0.8, hold: 0.2}
        - {offset: [0, 0, 0], orientation: [0.99219767, 0, -0.12467473, 0], duration: 1.2, hold: 0.2}
        - {offset: [0, 0, 0], orientation: [1, 0, 0, 0], duration: 0.8, hold: 0.3}
        - {offset: [0, 0, 0], orientation: [0.99219767, 0, 0, 0.12467473], duration: 0.8, hold: 0.2}
        - {offset: [0, 0, 0], orientation: [0.99219767, 0, 0, -0.12467473], duration: 1.2, hold: 0.2}
        - {offset: [0, 0, 0], orientation: [1, 0, 0, 0], duration: 0.8, hold: 0.3}
        - {offset: [0, 0, 0.05], orientation: [1, 0, 0, 0], duration: 0.8, hold: 0.2}
        - {offset: [0, 0, -0.05], orientation: [1, 0, 0, 0], duration: 1.2, hold: 0.2}
        - {offset: [0, 0, 0], orientation: [1, 0, 0, 0], duration: 0.8, hold: 0.5}
  events:
    - {time: 15.0, push: {body: trunk, force: [0.0, 39.4, 0.0], duration: 0.1}}
    - {time: 17.0, push: {body: trunk, force: [39.4, 0.0, 0.0], duration: 0.1}}
