<?xml version="1.0"?>
<!-- Drawn by c2g's arm family (engine/src/robot/arm_family.cpp). -->
<robot name="arm-007">
  <link name="base_link"/>
  <joint name="shoulder" type="revolute">
    <parent link="base_link"/>
    <child link="link1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.07201" upper="3.1059" effort="10" velocity="2.0"/>
  </joint>
  <link name="link1">
    <collision>
      <origin xyz="0.143438 0.0101163 0" rpy="0 1.5707963267948966 0.0704105"/>
      <geometry><cylinder radius="0.0235071" length="0.287588"/></geometry>
    </collision>
  </link>
  <joint name="elbow" type="revolute">
    <parent link="link1"/>
    <child link="link2"/>
    <origin xyz="0.286876 0.0202325 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.4738" upper="2.55862" effort="10" velocity="2.0"/>
  </joint>
  <link name="link2">
    <collision>
      <origin xyz="0.101562 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.0293753" length="0.203124"/></geometry>
    </collision>
  </link>
</robot>
