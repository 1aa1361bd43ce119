<?xml version="1.0"?>
<!-- Drawn by c2g's arm family (engine/src/robot/arm_family.cpp). -->
<robot name="arm-003">
  <link name="base_link">
    <collision>
      <origin xyz="0 0 0.0366192" rpy="0 0 0"/>
      <geometry><cylinder radius="0.0334866" length="0.0732383"/></geometry>
    </collision>
  </link>
  <joint name="yaw" type="revolute">
    <parent link="base_link"/>
    <child link="turret"/>
    <origin xyz="0 0 0.0732383" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.63282" upper="2.72146" effort="10" velocity="2.0"/>
  </joint>
  <link name="turret"/>
  <joint name="shoulder" type="revolute">
    <parent link="turret"/>
    <child link="link1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-0.374575" upper="1.20016" effort="10" velocity="2.0"/>
  </joint>
  <link name="link1">
    <collision>
      <origin xyz="0.0998312 -0.0143975 0" rpy="0 1.5707963267948966 -0.143231"/>
      <geometry><cylinder radius="0.0251229" length="0.201728"/></geometry>
    </collision>
  </link>
  <joint name="elbow" type="revolute">
    <parent link="link1"/>
    <child link="link2"/>
    <origin xyz="0.199662 -0.0287949 0" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-2.0402" upper="2.71626" effort="10" velocity="2.0"/>
  </joint>
  <link name="link2">
    <collision>
      <origin xyz="0.056024 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.0306383" length="0.112048"/></geometry>
    </collision>
  </link>
</robot>
