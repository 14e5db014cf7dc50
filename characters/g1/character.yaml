# Drafted by `luxogp character init`: what it guessed (check each, then `luxogp check`):
#   actuated joints: left_hip_pitch_joint, right_hip_pitch_joint, waist_yaw_joint, left_hip_roll_joint, right_hip_roll_joint, waist_roll_joint, left_hip_yaw_joint, right_hip_yaw_joint, waist_pitch_joint, left_knee_joint, right_knee_joint, left_shoulder_pitch_joint, right_shoulder_pitch_joint, left_ankle_pitch_joint, right_ankle_pitch_joint, left_shoulder_roll_joint, right_shoulder_roll_joint, left_ankle_roll_joint, right_ankle_roll_joint, left_shoulder_yaw_joint, right_shoulder_yaw_joint, left_elbow_joint, right_elbow_joint, left_wrist_roll_joint, right_wrist_roll_joint, left_wrist_pitch_joint, right_wrist_pitch_joint, left_wrist_yaw_joint, right_wrist_yaw_joint (every revolute and continuous joint); left alone: pelvis_contour_joint (fixed), logo_joint (fixed), head_joint (fixed), imu_in_torso_joint (fixed), imu_in_pelvis_joint (fixed), d435_joint (fixed), mid360_joint (fixed), left_hand_palm_joint (fixed), right_hand_palm_joint (fixed)
#   on the floor: left_ankle_roll_link, right_ankle_roll_link; fall links (neither on the floor nor on the way to it): pelvis, pelvis_contour_link, waist_yaw_link, imu_in_pelvis, waist_roll_link, torso_link, logo_link, head_link, imu_in_torso, d435_link, mid360_link, left_shoulder_pitch_link, right_shoulder_pitch_link, left_shoulder_roll_link, right_shoulder_roll_link, left_shoulder_yaw_link, right_shoulder_yaw_link, left_elbow_link, right_elbow_link, left_wrist_roll_link, right_wrist_roll_link, left_wrist_pitch_link, right_wrist_pitch_link, left_wrist_yaw_link, right_wrist_yaw_link, left_rubber_hand, right_rubber_hand
#   PD gains from the masses: gravity bends a joint at most 0.2 rad, a swing of at least 4 Hz, a leg twice as stiff as the body toppling over it, damping ratio 0.7 within what the explicit spring stands (kd dt / I <= 0.5, I what a joint turns when the others give; all the springs checked stable together), torque limits from the URDF's effort
#   joint left_hip_pitch_joint: the URDF's effort (88 N m) is below 1.2 x the 91.6 N m gravity needs at full stretch
#   joint right_hip_pitch_joint: the URDF's effort (88 N m) is below 1.2 x the 87.1 N m gravity needs at full stretch
#   max_dt 1/480 s: the springs are stable at that step, not at 1/240 s (the lightest links on the stiffest joints); give configs sim.dt: 1/480 or less
#   damped less than critically, as the explicit spring needs at sim.dt: left_hip_pitch_joint, right_hip_pitch_joint, left_hip_yaw_joint, right_hip_yaw_joint, waist_pitch_joint, left_ankle_pitch_joint, right_ankle_pitch_joint, left_ankle_roll_joint, right_ankle_roll_joint
#   velocity limits from the URDF: each motor's torque falls to nothing at its joint's <limit velocity> (a light link on a strong motor would otherwise spin up to hundreds of rad/s)
#   edited by hand: neutral pose a standing crouch (hips -25, knees 50, ankles -25 degrees, every other joint 0; at 0 the straight-legged figure creeps), start height 73.32 cm for it
name: g1
description: 'Unitree G1, a 1.3 m humanoid (example-robot-data 6.0.0, BSD-3): 29 actuated joints, drafted
  by luxogp character init; standing crouch by hand'
urdf: g1.urdf
base_link: pelvis
actuated_joints: [left_hip_pitch_joint, right_hip_pitch_joint, waist_yaw_joint, left_hip_roll_joint, right_hip_roll_joint,
  waist_roll_joint, left_hip_yaw_joint, right_hip_yaw_joint, waist_pitch_joint, left_knee_joint, right_knee_joint,
  left_shoulder_pitch_joint, right_shoulder_pitch_joint, left_ankle_pitch_joint, right_ankle_pitch_joint,
  left_shoulder_roll_joint, right_shoulder_roll_joint, left_ankle_roll_joint, right_ankle_roll_joint,
  left_shoulder_yaw_joint, right_shoulder_yaw_joint, left_elbow_joint, right_elbow_joint, left_wrist_roll_joint,
  right_wrist_roll_joint, left_wrist_pitch_joint, right_wrist_pitch_joint, left_wrist_yaw_joint, right_wrist_yaw_joint]
neutral_deg: {left_hip_pitch_joint: -25.0, right_hip_pitch_joint: -25.0, waist_yaw_joint: 0.0, left_hip_roll_joint: 0.0,
  right_hip_roll_joint: 0.0, waist_roll_joint: 0.0, left_hip_yaw_joint: 0.0, right_hip_yaw_joint: 0.0,
  waist_pitch_joint: 0.0, left_knee_joint: 50.0, right_knee_joint: 50.0, left_shoulder_pitch_joint: 0.0,
  right_shoulder_pitch_joint: 0.0, left_ankle_pitch_joint: -25.0, right_ankle_pitch_joint: -25.0, left_shoulder_roll_joint: 0.0,
  right_shoulder_roll_joint: 0.0, left_ankle_roll_joint: 0.0, right_ankle_roll_joint: 0.0, left_shoulder_yaw_joint: 0.0,
  right_shoulder_yaw_joint: 0.0, left_elbow_joint: 0.0, right_elbow_joint: 0.0, left_wrist_roll_joint: 0.0,
  right_wrist_roll_joint: 0.0, left_wrist_pitch_joint: 0.0, right_wrist_pitch_joint: 0.0, left_wrist_yaw_joint: 0.0,
  right_wrist_yaw_joint: 0.0}
pd:
  kp: {left_hip_pitch_joint: 458.0, right_hip_pitch_joint: 436.0, waist_yaw_joint: 87.4, left_hip_roll_joint: 425.0,
    right_hip_roll_joint: 428.0, waist_roll_joint: 366.0, left_hip_yaw_joint: 354.0, right_hip_yaw_joint: 354.0,
    waist_pitch_joint: 328.0, left_knee_joint: 292.0, right_knee_joint: 290.0, left_shoulder_pitch_joint: 71.8,
    right_shoulder_pitch_joint: 71.8, left_ankle_pitch_joint: 215.0, right_ankle_pitch_joint: 215.0, left_shoulder_roll_joint: 48.7,
    right_shoulder_roll_joint: 48.7, left_ankle_roll_joint: 219.0, right_ankle_roll_joint: 219.0, left_shoulder_yaw_joint: 30.0,
    right_shoulder_yaw_joint: 30.0, left_elbow_joint: 18.7, right_elbow_joint: 18.7, left_wrist_roll_joint: 1.14,
    right_wrist_roll_joint: 1.14, left_wrist_pitch_joint: 3.0, right_wrist_pitch_joint: 3.0, left_wrist_yaw_joint: 1.01,
    right_wrist_yaw_joint: 1.01}
  kd: {left_hip_pitch_joint: 4.37, right_hip_pitch_joint: 4.37, waist_yaw_joint: 4.87, left_hip_roll_joint: 11.6,
    right_hip_roll_joint: 11.6, waist_roll_joint: 18.3, left_hip_yaw_joint: 0.995, right_hip_yaw_joint: 0.996,
    waist_pitch_joint: 3.59, left_knee_joint: 4.02, right_knee_joint: 4.02, left_shoulder_pitch_joint: 4.0,
    right_shoulder_pitch_joint: 4.0, left_ankle_pitch_joint: 0.337, right_ankle_pitch_joint: 0.337, left_shoulder_roll_joint: 2.71,
    right_shoulder_roll_joint: 2.71, left_ankle_roll_joint: 0.0532, right_ankle_roll_joint: 0.0532, left_shoulder_yaw_joint: 1.6,
    right_shoulder_yaw_joint: 1.6, left_elbow_joint: 1.04, right_elbow_joint: 1.04, left_wrist_roll_joint: 0.0538,
    right_wrist_roll_joint: 0.0538, left_wrist_pitch_joint: 0.167, right_wrist_pitch_joint: 0.167, left_wrist_yaw_joint: 0.0563,
    right_wrist_yaw_joint: 0.0563}
  torque_limit: {left_hip_pitch_joint: 88.0, right_hip_pitch_joint: 88.0, waist_yaw_joint: 88.0, left_hip_roll_joint: 139.0,
    right_hip_roll_joint: 139.0, waist_roll_joint: 35.0, left_hip_yaw_joint: 88.0, right_hip_yaw_joint: 88.0,
    waist_pitch_joint: 35.0, left_knee_joint: 139.0, right_knee_joint: 139.0, left_shoulder_pitch_joint: 25.0,
    right_shoulder_pitch_joint: 25.0, left_ankle_pitch_joint: 35.0, right_ankle_pitch_joint: 35.0, left_shoulder_roll_joint: 25.0,
    right_shoulder_roll_joint: 25.0, left_ankle_roll_joint: 35.0, right_ankle_roll_joint: 35.0, left_shoulder_yaw_joint: 25.0,
    right_shoulder_yaw_joint: 25.0, left_elbow_joint: 25.0, right_elbow_joint: 25.0, left_wrist_roll_joint: 25.0,
    right_wrist_roll_joint: 25.0, left_wrist_pitch_joint: 5.0, right_wrist_pitch_joint: 5.0, left_wrist_yaw_joint: 5.0,
    right_wrist_yaw_joint: 5.0}
  velocity_limit: {left_hip_pitch_joint: 32.0, right_hip_pitch_joint: 32.0, waist_yaw_joint: 32.0, left_hip_roll_joint: 20.0,
    right_hip_roll_joint: 20.0, waist_roll_joint: 30.0, left_hip_yaw_joint: 32.0, right_hip_yaw_joint: 32.0,
    waist_pitch_joint: 30.0, left_knee_joint: 20.0, right_knee_joint: 20.0, left_shoulder_pitch_joint: 37.0,
    right_shoulder_pitch_joint: 37.0, left_ankle_pitch_joint: 30.0, right_ankle_pitch_joint: 30.0, left_shoulder_roll_joint: 37.0,
    right_shoulder_roll_joint: 37.0, left_ankle_roll_joint: 30.0, right_ankle_roll_joint: 30.0, left_shoulder_yaw_joint: 37.0,
    right_shoulder_yaw_joint: 37.0, left_elbow_joint: 37.0, right_elbow_joint: 37.0, left_wrist_roll_joint: 37.0,
    right_wrist_roll_joint: 37.0, left_wrist_pitch_joint: 22.0, right_wrist_pitch_joint: 22.0, left_wrist_yaw_joint: 22.0,
    right_wrist_yaw_joint: 22.0}
fall_links: [pelvis, pelvis_contour_link, waist_yaw_link, imu_in_pelvis, waist_roll_link, torso_link,
  logo_link, head_link, imu_in_torso, d435_link, mid360_link, left_shoulder_pitch_link, right_shoulder_pitch_link,
  left_shoulder_roll_link, right_shoulder_roll_link, left_shoulder_yaw_link, right_shoulder_yaw_link,
  left_elbow_link, right_elbow_link, left_wrist_roll_link, right_wrist_roll_link, left_wrist_pitch_link,
  right_wrist_pitch_link, left_wrist_yaw_link, right_wrist_yaw_link, left_rubber_hand, right_rubber_hand]
max_tilt_deg: 60.0
start:
  base_position: [0.0, 0.0, 0.7332]
  base_yaw_deg: 0.0
max_dt: 1/480
