<?xml version="1.0"?>
<!-- Drawn by c2g's arm family (engine/src/robot/arm_family.cpp). -->
<robot name="arm-007">
  <link name="base_link">
    <collision>
      <origin xyz="0 0 0.0295619" rpy="0 0 0"/>
      <geometry><cylinder radius="0.0409145" length="0.0591238"/></geometry>
    </collision>
  </link>
  <joint name="yaw" type="revolute">
    <parent link="base_link"/>
    <child link="turret"/>
    <origin xyz="0 0 0.0591238" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.03972" upper="2.66263" effort="10" velocity="2.0"/>
  </joint>
  <link name="turret"/>
  <joint name="shoulder" type="revolute">
    <parent link="turret"/>
    <child link="link1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-0.446827" upper="1.27504" effort="10" velocity="2.0"/>
  </joint>
  <link name="link1">
    <collision>
      <origin xyz="0.0928909 -0.00589039 0" rpy="0 1.5707963267948966 -0.0633272"/>
      <geometry><cylinder radius="0.0102849" length="0.186155"/></geometry>
    </collision>
  </link>
  <joint name="elbow" type="revolute">
    <parent link="link1"/>
    <child link="link2"/>
    <origin xyz="0.185782 -0.0117808 0" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-2.36294" upper="2.82561" effort="10" velocity="2.0"/>
  </joint>
  <link name="link2">
    <collision>
      <origin xyz="0.131793 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.00596789" length="0.263585"/></geometry>
    </collision>
  </link>
  <joint name="wrist" type="revolute">
    <parent link="link2"/>
    <child link="link3"/>
    <origin xyz="0.263585 0 0" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-3.14159" upper="3.14159" effort="10" velocity="2.0"/>
  </joint>
  <link name="link3">
    <collision>
      <origin xyz="0.0203166 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.00596789" length="0.0406332"/></geometry>
    </collision>
  </link>
</robot>
