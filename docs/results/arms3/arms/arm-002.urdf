<?xml version="1.0"?>
<!-- Drawn by c2g's arm family (engine/src/robot/arm_family.cpp). -->
<robot name="arm-002">
  <link name="base_link">
    <collision>
      <origin xyz="0 0 0.0297104" rpy="0 0 0"/>
      <geometry><cylinder radius="0.0213891" length="0.0594207"/></geometry>
    </collision>
  </link>
  <joint name="yaw" type="revolute">
    <parent link="base_link"/>
    <child link="turret"/>
    <origin xyz="0 0 0.0594207" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.39587" upper="2.98451" effort="10" velocity="2.0"/>
  </joint>
  <link name="turret"/>
  <joint name="shoulder" type="revolute">
    <parent link="turret"/>
    <child link="link1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 -0.961555 -0.274612"/>
    <limit lower="-0.584277" upper="1.50326" effort="10" velocity="2.0"/>
  </joint>
  <link name="link1">
    <collision>
      <origin xyz="0.128795 0.00358806 0" rpy="0 1.5707963267948966 0.0278514"/>
      <geometry><cylinder radius="0.0096202" length="0.25769"/></geometry>
    </collision>
  </link>
  <joint name="elbow" type="revolute">
    <parent link="link1"/>
    <child link="link2"/>
    <origin xyz="0.25759 0.00717611 0" rpy="0 0 0"/>
    <axis xyz="0 -0.998451 -0.0556455"/>
    <limit lower="-2.16031" upper="2.45616" effort="10" velocity="2.0"/>
  </joint>
  <link name="link2">
    <collision>
      <origin xyz="0.111322 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.0379123" length="0.222644"/></geometry>
    </collision>
  </link>
</robot>
