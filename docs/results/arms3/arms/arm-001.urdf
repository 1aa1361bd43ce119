<?xml version="1.0"?>
<!-- Drawn by c2g's arm family (engine/src/robot/arm_family.cpp). -->
<robot name="arm-001">
  <link name="base_link">
    <collision>
      <origin xyz="0 0 0.0932314" rpy="0 0 0"/>
      <geometry><cylinder radius="0.0254437" length="0.186463"/></geometry>
    </collision>
  </link>
  <joint name="yaw" type="revolute">
    <parent link="base_link"/>
    <child link="turret"/>
    <origin xyz="0 0 0.186463" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.83591" upper="2.85453" effort="10" velocity="2.0"/>
  </joint>
  <link name="turret"/>
  <joint name="shoulder" type="revolute">
    <parent link="turret"/>
    <child link="link1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 -0.969948 -0.243311"/>
    <limit lower="-0.177243" upper="1.31628" effort="10" velocity="2.0"/>
  </joint>
  <link name="link1">
    <collision>
      <origin xyz="0.143186 -0.0138424 0" rpy="0 1.5707963267948966 -0.0963744"/>
      <geometry><cylinder radius="0.0232913" length="0.287708"/></geometry>
    </collision>
  </link>
  <joint name="elbow" type="revolute">
    <parent link="link1"/>
    <child link="link2"/>
    <origin xyz="0.286373 -0.0276848 0" rpy="0 0 0"/>
    <axis xyz="0 -0.994914 0.100724"/>
    <limit lower="-2.6415" upper="2.13164" effort="10" velocity="2.0"/>
  </joint>
  <link name="link2">
    <collision>
      <origin xyz="0.0844006 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.0426048" length="0.168801"/></geometry>
    </collision>
  </link>
</robot>
