# A four-legged stool creature (tools/make_characters.py writes the URDF).
name: stool
description: A stool creature - a 20 x 14 cm seat on four 10 cm legs, each with a pitch hip; 4 joints.
urdf: stool.urdf
base_link: seat
# Actuated joints, in order: they become the terminals a0 .. a3.
actuated_joints: [front_left_hip, front_right_hip, back_left_hip, back_right_hip]
neutral_deg: {front_left_hip: 0.0, front_right_hip: 0.0, back_left_hip: 0.0, back_right_hip: 0.0}
# Its springs are stable at a step of 1/480 s, not at 1/240 s (where one step's spectral radius is 2.35: the
# light segments' damping, kd dt / I, is over 2 once the other joints give); configs give sim.dt: 1/480.
max_dt: 1/480
pd:
  kp: 3.0
  kd: 0.05
  torque_limit: 3.0
# The seat touching the floor means it collapsed.
fall_links: [seat]
max_tilt_deg: 60.0
start:
  base_position: [0.0, 0.0, 0.1155]   # standing on its legs
  base_yaw_deg: 0.0
