a: &a [*a]
robot: &r
  urdf_url: package://example-robot-data/robots/panda_description/urdf/panda.urdf
  base_type: fixed
controller:
  <<: *r
  tasks: [*a, *a]
