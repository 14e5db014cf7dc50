# A test character: a weighted box with one arm on a pitch hinge.
name: stick
description: A box with one 15 cm arm on a pitch hinge (a plugin's test character).
urdf: stick.urdf
base_link: base
actuated_joints: [hinge]
neutral_deg: {hinge: 20.0}
pd: {kp: 3.0, kd: 0.06, torque_limit: 3.0}
fall_links: [arm]
max_tilt_deg: 60.0
start:
  base_position: [0.0, 0.0, 0.02]
