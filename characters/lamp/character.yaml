# What luxogp needs to know about the lamp beyond its URDF.
name: lamp
description: A Luxo-like desk lamp - weighted base, two 20 cm arms and a shade; 3 pitch joints.
urdf: lamp.urdf
base_link: base
# Actuated joints, in order: they become the terminals a0, a1, a2.
actuated_joints: [j0, j1, j2]
# Neutral pose (degrees). Controllers output the desired angle relative to it.
neutral_deg: {j0: 30.0, j1: -100.0, j2: 100.0}
# Damped angular spring at every actuated joint: torque = kp (desired - angle) - kd velocity.
pd:
  kp: 6.0            # N m / rad
  kd: 0.12           # N m s / rad
  torque_limit: 6.0  # N m
# Contact of any of these links with the floor means "hit its head / fell over".
fall_links: [lower_arm, upper_arm, head]
# The base tilting more than this from upright also counts as falling over.
max_tilt_deg: 60.0
start:
  base_position: [0.0, 0.0, 0.0125]   # the base rests on the floor
  base_yaw_deg: 0.0
