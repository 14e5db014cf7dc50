<?xml version="1.0"?>
<!-- A test character. Box 0.12 x 0.08 x 0.04 m, 0.4 kg; arm 0.015 x 0.015 x 0.15 m, 0.05 kg
     (solid-box inertias: m (b^2 + c^2) / 12). -->
<robot name="stick">
  <link name="base">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.4"/>
      <inertia ixx="0.000266667" ixy="0" ixz="0" iyy="0.000533333" iyz="0" izz="0.000693333"/>
    </inertial>
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><box size="0.12 0.08 0.04"/></geometry></visual>
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><box size="0.12 0.08 0.04"/></geometry></collision>
  </link>
  <link name="arm">
    <inertial>
      <origin xyz="0 0 0.075" rpy="0 0 0"/>
      <mass value="0.05"/>
      <inertia ixx="9.46875e-05" ixy="0" ixz="0" iyy="9.46875e-05" iyz="0" izz="1.875e-06"/>
    </inertial>
    <visual><origin xyz="0 0 0.075" rpy="0 0 0"/><geometry><box size="0.015 0.015 0.15"/></geometry></visual>
    <collision><origin xyz="0 0 0.075" rpy="0 0 0"/><geometry><box size="0.015 0.015 0.15"/></geometry></collision>
  </link>
  <joint name="hinge" type="revolute">
    <parent link="base"/>
    <child link="arm"/>
    <origin xyz="0 0 0.02" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.5" upper="1.5" effort="3" velocity="30"/>
  </joint>
</robot>
