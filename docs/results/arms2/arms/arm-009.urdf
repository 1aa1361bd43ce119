<?xml version="1.0"?>
<!-- Drawn by c2g's arm family (engine/src/robot/arm_family.cpp). -->
<robot name="arm-009">
  <link name="base_link"/>
  <joint name="shoulder" type="revolute">
    <parent link="base_link"/>
    <child link="link1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.4586" upper="2.7829" effort="10" velocity="2.0"/>
  </joint>
  <link name="link1">
    <collision>
      <origin xyz="0.0923858 -0.00262183 0" rpy="0 1.5707963267948966 -0.0283715"/>
      <geometry><cylinder radius="0.0379473" length="0.184846"/></geometry>
    </collision>
  </link>
  <joint name="elbow" type="revolute">
    <parent link="link1"/>
    <child link="link2"/>
    <origin xyz="0.184772 -0.00524365 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.80627" upper="2.32164" effort="10" velocity="2.0"/>
  </joint>
  <link name="link2">
    <collision>
      <origin xyz="0.0618747 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.0323153" length="0.123749"/></geometry>
    </collision>
  </link>
</robot>
