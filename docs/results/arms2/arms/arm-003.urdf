<?xml version="1.0"?>
<!-- Drawn by c2g's arm family (engine/src/robot/arm_family.cpp). -->
<robot name="arm-003">
  <link name="base_link"/>
  <joint name="shoulder" type="revolute">
    <parent link="base_link"/>
    <child link="link1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.29144" upper="2.7206" effort="10" velocity="2.0"/>
  </joint>
  <link name="link1">
    <collision>
      <origin xyz="0.0762211 -0.00380939 0" rpy="0 1.5707963267948966 -0.0499366"/>
      <geometry><cylinder radius="0.0233499" length="0.152632"/></geometry>
    </collision>
  </link>
  <joint name="elbow" type="revolute">
    <parent link="link1"/>
    <child link="link2"/>
    <origin xyz="0.152442 -0.00761879 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.97206" upper="2.49649" effort="10" velocity="2.0"/>
  </joint>
  <link name="link2">
    <collision>
      <origin xyz="0.112652 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.0444387" length="0.225304"/></geometry>
    </collision>
  </link>
</robot>
