<?xml version="1.0"?>
<!-- Drawn by c2g's arm family (engine/src/robot/arm_family.cpp). -->
<robot name="arm-000">
  <link name="base_link"/>
  <joint name="shoulder" type="revolute">
    <parent link="base_link"/>
    <child link="link1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.98056" upper="2.38346" effort="10" velocity="2.0"/>
  </joint>
  <link name="link1">
    <collision>
      <origin xyz="0.129642 0.00516615 0" rpy="0 1.5707963267948966 0.0398283"/>
      <geometry><cylinder radius="0.0185277" length="0.25949"/></geometry>
    </collision>
  </link>
  <joint name="elbow" type="revolute">
    <parent link="link1"/>
    <child link="link2"/>
    <origin xyz="0.259284 0.0103323 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.6113" upper="2.92285" effort="10" velocity="2.0"/>
  </joint>
  <link name="link2">
    <collision>
      <origin xyz="0.115358 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.0370762" length="0.230716"/></geometry>
    </collision>
  </link>
</robot>
