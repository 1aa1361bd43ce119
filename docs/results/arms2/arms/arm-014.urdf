<?xml version="1.0"?>
<!-- Drawn by c2g's arm family (engine/src/robot/arm_family.cpp). -->
<robot name="arm-014">
  <link name="base_link"/>
  <joint name="shoulder" type="revolute">
    <parent link="base_link"/>
    <child link="link1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.23361" upper="2.23941" effort="10" velocity="2.0"/>
  </joint>
  <link name="link1">
    <collision>
      <origin xyz="0.128006 -0.0117192 0" rpy="0 1.5707963267948966 -0.091298"/>
      <geometry><cylinder radius="0.030285" length="0.257082"/></geometry>
    </collision>
  </link>
  <joint name="elbow" type="revolute">
    <parent link="link1"/>
    <child link="link2"/>
    <origin xyz="0.256011 -0.0234385 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.52368" upper="2.2438" effort="10" velocity="2.0"/>
  </joint>
  <link name="link2">
    <collision>
      <origin xyz="0.0730226 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.0205767" length="0.146045"/></geometry>
    </collision>
  </link>
  <joint name="wrist" type="revolute">
    <parent link="link2"/>
    <child link="link3"/>
    <origin xyz="0.146045 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.14159" upper="3.14159" effort="10" velocity="2.0"/>
  </joint>
  <link name="link3">
    <collision>
      <origin xyz="0.0439718 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.0205767" length="0.0879436"/></geometry>
    </collision>
  </link>
</robot>
