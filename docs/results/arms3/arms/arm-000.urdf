<?xml version="1.0"?>
<!-- Drawn by c2g's arm family (engine/src/robot/arm_family.cpp). -->
<robot name="arm-000">
  <link name="base_link">
    <collision>
      <origin xyz="0 0 0.0885896" rpy="0 0 0"/>
      <geometry><cylinder radius="0.0362312" length="0.177179"/></geometry>
    </collision>
  </link>
  <joint name="yaw" type="revolute">
    <parent link="base_link"/>
    <child link="turret"/>
    <origin xyz="0 0 0.177179" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.21377" upper="2.25423" effort="10" velocity="2.0"/>
  </joint>
  <link name="turret"/>
  <joint name="shoulder" type="revolute">
    <parent link="turret"/>
    <child link="link1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-0.331183" upper="1.49413" effort="10" velocity="2.0"/>
  </joint>
  <link name="link1">
    <collision>
      <origin xyz="0.0830273 -0.00671732 0" rpy="0 1.5707963267948966 -0.0807292"/>
      <geometry><cylinder radius="0.0330784" length="0.166597"/></geometry>
    </collision>
  </link>
  <joint name="elbow" type="revolute">
    <parent link="link1"/>
    <child link="link2"/>
    <origin xyz="0.166055 -0.0134346 0" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-2.62244" upper="1.96404" effort="10" velocity="2.0"/>
  </joint>
  <link name="link2">
    <collision>
      <origin xyz="0.0900261 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.0347139" length="0.180052"/></geometry>
    </collision>
  </link>
</robot>
