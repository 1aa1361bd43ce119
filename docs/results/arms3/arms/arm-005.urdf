<?xml version="1.0"?>
<!-- Drawn by c2g's arm family (engine/src/robot/arm_family.cpp). -->
<robot name="arm-005">
  <link name="base_link">
    <collision>
      <origin xyz="0 0 0.0484357" rpy="0 0 0"/>
      <geometry><cylinder radius="0.0157775" length="0.0968715"/></geometry>
    </collision>
  </link>
  <joint name="yaw" type="revolute">
    <parent link="base_link"/>
    <child link="turret"/>
    <origin xyz="0 0 0.0968715" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.54368" upper="2.87365" effort="10" velocity="2.0"/>
  </joint>
  <link name="turret"/>
  <joint name="shoulder" type="revolute">
    <parent link="turret"/>
    <child link="link1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 -0.969121 0.246586"/>
    <limit lower="-0.374742" upper="1.38932" effort="10" velocity="2.0"/>
  </joint>
  <link name="link1">
    <collision>
      <origin xyz="0.134431 -0.00788222 0" rpy="0 1.5707963267948966 -0.0585671"/>
      <geometry><cylinder radius="0.043006" length="0.269323"/></geometry>
    </collision>
  </link>
  <joint name="elbow" type="revolute">
    <parent link="link1"/>
    <child link="link2"/>
    <origin xyz="0.268861 -0.0157644 0" rpy="0 0 0"/>
    <axis xyz="0 -0.998928 -0.0462849"/>
    <limit lower="-2.72537" upper="2.27205" effort="10" velocity="2.0"/>
  </joint>
  <link name="link2">
    <collision>
      <origin xyz="0.0729862 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.0121895" length="0.145972"/></geometry>
    </collision>
  </link>
  <joint name="wrist" type="revolute">
    <parent link="link2"/>
    <child link="link3"/>
    <origin xyz="0.145972 0 0" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-3.14159" upper="3.14159" effort="10" velocity="2.0"/>
  </joint>
  <link name="link3">
    <collision>
      <origin xyz="0.0375832 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.0121895" length="0.0751663"/></geometry>
    </collision>
  </link>
</robot>
