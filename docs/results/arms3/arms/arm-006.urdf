<?xml version="1.0"?>
<!-- Drawn by c2g's arm family (engine/src/robot/arm_family.cpp). -->
<robot name="arm-006">
  <link name="base_link">
    <collision>
      <origin xyz="0 0 0.0296441" rpy="0 0 0"/>
      <geometry><cylinder radius="0.0364353" length="0.0592883"/></geometry>
    </collision>
  </link>
  <joint name="yaw" type="revolute">
    <parent link="base_link"/>
    <child link="turret"/>
    <origin xyz="0 0 0.0592883" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9508" upper="2.64693" effort="10" velocity="2.0"/>
  </joint>
  <link name="turret"/>
  <joint name="shoulder" type="revolute">
    <parent link="turret"/>
    <child link="link1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 -0.988237 -0.152929"/>
    <limit lower="-0.337593" upper="1.31766" effort="10" velocity="2.0"/>
  </joint>
  <link name="link1">
    <collision>
      <origin xyz="0.114041 -0.0107753 0" rpy="0 1.5707963267948966 -0.0942067"/>
      <geometry><cylinder radius="0.0428044" length="0.229098"/></geometry>
    </collision>
  </link>
  <joint name="elbow" type="revolute">
    <parent link="link1"/>
    <child link="link2"/>
    <origin xyz="0.228082 -0.0215507 0" rpy="0 0 0"/>
    <axis xyz="0 -0.961087 -0.276247"/>
    <limit lower="-2.60682" upper="2.11134" effort="10" velocity="2.0"/>
  </joint>
  <link name="link2">
    <collision>
      <origin xyz="0.113603 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.0260194" length="0.227205"/></geometry>
    </collision>
  </link>
  <joint name="wrist" type="revolute">
    <parent link="link2"/>
    <child link="link3"/>
    <origin xyz="0.227205 0 0" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-3.14159" upper="3.14159" effort="10" velocity="2.0"/>
  </joint>
  <link name="link3">
    <collision>
      <origin xyz="0.0173564 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.0153319" length="0.0347127"/></geometry>
    </collision>
  </link>
</robot>
