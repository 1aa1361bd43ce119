<?xml version="1.0"?>
<!-- Drawn by c2g's arm family (engine/src/robot/arm_family.cpp). -->
<robot name="arm-008">
  <link name="base_link"/>
  <joint name="shoulder" type="revolute">
    <parent link="base_link"/>
    <child link="link1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.50308" upper="2.61718" effort="10" velocity="2.0"/>
  </joint>
  <link name="link1">
    <collision>
      <origin xyz="0.122359 -0.00575164 0" rpy="0 1.5707963267948966 -0.0469716"/>
      <geometry><cylinder radius="0.0140575" length="0.244989"/></geometry>
    </collision>
  </link>
  <joint name="elbow" type="revolute">
    <parent link="link1"/>
    <child link="link2"/>
    <origin xyz="0.244718 -0.0115033 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.25074" upper="2.40947" effort="10" velocity="2.0"/>
  </joint>
  <link name="link2">
    <collision>
      <origin xyz="0.122641 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.0339516" length="0.245282"/></geometry>
    </collision>
  </link>
</robot>
