<?xml version="1.0"?>
<!-- Drawn by c2g's arm family (engine/src/robot/arm_family.cpp). -->
<robot name="arm-009">
  <link name="base_link">
    <collision>
      <origin xyz="0 0 0.021697" rpy="0 0 0"/>
      <geometry><cylinder radius="0.0250466" length="0.0433941"/></geometry>
    </collision>
  </link>
  <joint name="yaw" type="revolute">
    <parent link="base_link"/>
    <child link="turret"/>
    <origin xyz="0 0 0.0433941" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.92098" upper="2.9634" effort="10" velocity="2.0"/>
  </joint>
  <link name="turret"/>
  <joint name="shoulder" type="revolute">
    <parent link="turret"/>
    <child link="link1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-0.164331" upper="1.44625" effort="10" velocity="2.0"/>
  </joint>
  <link name="link1">
    <collision>
      <origin xyz="0.0843131 0.0168856 0" rpy="0 1.5707963267948966 0.197658"/>
      <geometry><cylinder radius="0.0142027" length="0.171975"/></geometry>
    </collision>
  </link>
  <joint name="elbow" type="revolute">
    <parent link="link1"/>
    <child link="link2"/>
    <origin xyz="0.168626 0.0337713 0" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-2.73225" upper="2.2962" effort="10" velocity="2.0"/>
  </joint>
  <link name="link2">
    <collision>
      <origin xyz="0.112764 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.0108578" length="0.225529"/></geometry>
    </collision>
  </link>
</robot>
