# An inchworm: five segments in a row (tools/make_characters.py writes the URDF).
name: inchworm
description: An inchworm - five 6 cm segments in a row on the floor, four pitch joints; moves by waves.
urdf: inchworm.urdf
base_link: seg2   # the middle segment: its centre is the worm's position
# Actuated joints, in order: front two, then back two (terminals a0 .. a3).
actuated_joints: [seg2_seg3, seg3_seg4, seg2_seg1, seg1_seg0]
neutral_deg: {}   # lying straight
# Its springs are stable at a step of 1/960 s, not at 1/240 s (where one step's spectral radius is 6.8: the
# light segments' damping, kd dt / I, is over 2 once the other joints give); configs give sim.dt: 1/960.
max_dt: 1/960
pd:
  kp: 0.6
  kd: 0.01
  torque_limit: 0.4
fall_links: []    # it lies on the floor; turning over (the tilt below) is its fall
max_tilt_deg: 60.0
start:
  base_position: [0.0, 0.0, 0.0105]
  base_yaw_deg: 0.0
