# Talos standing on both feet: its centre of mass goes over the left foot,
# over the right foot and back to the middle, then it takes two lateral
# pushes on the torso (120 N for 0.1 s each, 12 N.s) and recovers. (At
# 150 N the push's moment about the outer sole edge, 180 N.m at the torso's
# height, exceeds what the weight can oppose there, 120 N.m: a foot tips.)
#   orca sim examples/talos_balance.yaml --out out/talos_balance
# The feet of talos_reduced_box.urdf collide through boxes (21 x 13 cm); the
# contact rectangles stay 1.5 cm inside them.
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
  duration: 12.0
  # The sole frames 3 mm above the bottoms of the foot boxes, on the floor.
  initial_base_pose: {position: [0.0, 0.0, 1.0223], orientation: [1.0, 0.0, 0.0, 0.0]}
  trajectories:
    - task: com
      start: 0.5
      waypoints:   # the feet are 17 cm apart, the CoM starts between them
        - {offset: [0.0, 0.06, 0.0], duration: 1.5, hold: 0.5}
        - {offset: [0.0, -0.06, 0.0], duration: 2.5, hold: 0.5}
        - {offset: [0.0, 0.0, 0.0], duration: 1.5, hold: 1.0}
  events:
    - {time: 8.5, push: {body: torso_2_link, force: [0.0, 120.0, 0.0], duration: 0.1}}
    - {time: 10.5, push: {body: torso_2_link, force: [0.0, -120.0, 0.0], duration: 0.1}}
