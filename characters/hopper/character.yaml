# A one-legged hopper: foot, shin, thigh and body (tools/make_characters.py writes the URDF).
name: hopper
description: A one-legged hopper - flat foot, 14 cm shin and thigh, a heavy body; 3 pitch joints.
urdf: hopper.urdf
base_link: foot
# Actuated joints, in order: they become the terminals a0, a1, a2.
actuated_joints: [ankle, knee, hip]
# A crouched Z: shin leaning forward, thigh back, body level above the foot.
neutral_deg: {ankle: 25.0, knee: -50.0, hip: 25.0}
pd:                  # kd is kept low: the PD law is explicit, and kd dt / I must stay well under 2
  kp: 8.0            # N m / rad          for the lightest link (the shin, I = 3.5e-4 kg m^2 at the ankle)
  kd: 0.05           # N m s / rad
  torque_limit: 4.0  # N m (more flings the light hopper metres away)
fall_links: [thigh, body]
max_tilt_deg: 60.0
start:
  base_position: [0.0, 0.0, 0.01]   # the foot rests on the floor
  base_yaw_deg: 0.0
