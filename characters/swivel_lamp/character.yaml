# The lamp on a turntable (tools/make_characters.py writes the URDF).
name: swivel_lamp
description: The lamp on a turntable - a yaw joint under the arms, then the lamp's 3 pitch joints; turns to a goal.
urdf: swivel_lamp.urdf
base_link: base
# Actuated joints, in order: they become the terminals a0 .. a3.
actuated_joints: [swivel, j0, j1, j2]
neutral_deg: {swivel: 0.0, j0: 30.0, j1: -100.0, j2: 100.0}
pd:
  kp: 6.0
  kd: 0.12
  torque_limit: 6.0
fall_links: [lower_arm, upper_arm, head]
max_tilt_deg: 60.0
start:
  base_position: [0.0, 0.0, 0.0125]
  base_yaw_deg: 0.0
