# Solo, the Open Dynamic Robot Initiative's 8-joint quadruped (BSD-3-Clause; where it comes from and its licence:
# LICENSE), its URDF as it comes but for the mesh paths (package:// made relative). Drafted by
# `luxogp character init`, then edited: a crouched neutral pose and Solo's real motor torque.
name: solo
description: Solo, an open-source 8-joint quadruped (ODRI, BSD-3) - 2.5 kg, knees bent, 4 pitch joints a side
urdf: solo.urdf
base_link: base_link
actuated_joints: [FL_HFE, FR_HFE, HL_HFE, HR_HFE, FL_KFE, FR_KFE, HL_KFE, HR_KFE]
# Solo's standing pose: hips 45 degrees, knees 90, the front knees pointing back and the hind ones forward
# (every joint at 0 stands too, legs straight, but leaves the legs no travel to push with)
neutral_deg: {FL_HFE: 45.0, FR_HFE: 45.0, HL_HFE: -45.0, HR_HFE: -45.0,
              FL_KFE: -90.0, FR_KFE: -90.0, HL_KFE: 90.0, HR_KFE: 90.0}
pd:
  kp: 6.0   # N m / rad: a crouched leg carries a quarter of 2.5 kg about 0.1 m out, 0.1 rad of sag
  kd: {FL_HFE: 0.147, FR_HFE: 0.147, HL_HFE: 0.147, HR_HFE: 0.147, FL_KFE: 0.0412, FR_KFE: 0.0412,
       HL_KFE: 0.0412, HR_KFE: 0.0412}   # the draft's: kd dt / I at most 0.5 for each joint's inertia
  torque_limit: 2.7   # N m: Solo's motor and 9:1 belt drive (the URDF's effort of 1000 is a placeholder)
fall_links: [base_link]
max_tilt_deg: 60.0
start:
  base_position: [0.0, 0.0, 0.244]   # the feet 1 mm above the floor in the neutral pose
  base_yaw_deg: 0.0
