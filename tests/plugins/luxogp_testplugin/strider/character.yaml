# A test character: a box on two legs whose links have several collision shapes each.
name: strider
description: A box on two 9 cm legs, each link of several collision shapes (a plugin's test character).
urdf: strider.urdf
base_link: base
actuated_joints: [front_hinge, back_hinge]
neutral_deg: {front_hinge: 0.0, back_hinge: 0.0}
pd: {kp: 3.0, kd: 0.03, torque_limit: 3.0}   # kd 0.05 grew each step 1.92-fold (springs' stability contract)
fall_links: [base]
max_tilt_deg: 60.0
start:
  base_position: [0.0, 0.0, 0.1]   # the feet on the floor
