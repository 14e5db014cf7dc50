<?xml version="1.0"?>
<!-- A test character whose links are made of several collision shapes: a 0.12 x 0.08 x 0.04 m,
     0.4 kg box (a body and a bumper) on two 9 cm legs, each a shank with a foot pad and a toe
     (solid-box inertias: m (b^2 + c^2) / 12). Several shapes a link make pybullet's restoreState
     incomplete (bullet3 #4387): tests/test_contracts.py runs its cases in any order. -->
<robot name="strider">
  <link name="base">
    <inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="0.4"/>
      <inertia ixx="0.000266667" ixy="0" ixz="0" iyy="0.000533333" iyz="0" izz="0.000693333"/></inertial>
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><box size="0.12 0.08 0.04"/></geometry></visual>
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><box size="0.12 0.08 0.04"/></geometry></collision>
    <collision><origin xyz="0.065 0 0.01" rpy="0 0 0"/><geometry><sphere radius="0.012"/></geometry></collision>
  </link>
  <link name="front">
    <inertial><origin xyz="0 0 -0.045" rpy="0 0 0"/><mass value="0.05"/>
      <inertia ixx="3.46875e-05" ixy="0" ixz="0" iyy="3.46875e-05" iyz="0" izz="1.875e-06"/></inertial>
    <visual><origin xyz="0 0 -0.04" rpy="0 0 0"/><geometry><box size="0.015 0.015 0.08"/></geometry></visual>
    <collision><origin xyz="0 0 -0.04" rpy="0 0 0"/><geometry><box size="0.015 0.015 0.08"/></geometry></collision>
    <collision><origin xyz="-0.01 0 -0.085" rpy="0 0 0"/><geometry><box size="0.03 0.04 0.01"/></geometry></collision>
    <collision><origin xyz="0.015 0 -0.085" rpy="0 0 0"/><geometry><sphere radius="0.006"/></geometry></collision>
  </link>
  <joint name="front_hinge" type="revolute">
    <parent link="base"/><child link="front"/>
    <origin xyz="0.05 0 -0.01" rpy="0 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-1.2" upper="1.2" effort="3" velocity="30"/>
  </joint>
  <link name="back">
    <inertial><origin xyz="0 0 -0.045" rpy="0 0 0"/><mass value="0.05"/>
      <inertia ixx="3.46875e-05" ixy="0" ixz="0" iyy="3.46875e-05" iyz="0" izz="1.875e-06"/></inertial>
    <visual><origin xyz="0 0 -0.04" rpy="0 0 0"/><geometry><box size="0.015 0.015 0.08"/></geometry></visual>
    <collision><origin xyz="0 0 -0.04" rpy="0 0 0"/><geometry><box size="0.015 0.015 0.08"/></geometry></collision>
    <collision><origin xyz="-0.01 0 -0.085" rpy="0 0 0"/><geometry><box size="0.03 0.04 0.01"/></geometry></collision>
    <collision><origin xyz="0.015 0 -0.085" rpy="0 0 0"/><geometry><sphere radius="0.006"/></geometry></collision>
  </link>
  <joint name="back_hinge" type="revolute">
    <parent link="base"/><child link="back"/>
    <origin xyz="-0.05 0 -0.01" rpy="0 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-1.2" upper="1.2" effort="3" velocity="30"/>
  </joint>
</robot>
