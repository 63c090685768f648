robot:
  urdf_url: [package://example-robot-data/robots/panda_description/urdf/panda.urdf]
  base_type: {fixed: true}
  home_posture: "zero"
controller:
  qp_solver: 3
  qp_iteration_budget: 1e400
  qp_time_budget: .nan
  tasks: {name: hand}
  constraints:
    - name: torque_limits
      type: JointTorqueLimitConstraint
      min: [.inf, -.inf, .nan]
