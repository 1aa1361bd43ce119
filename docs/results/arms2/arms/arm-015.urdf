<?xml version="1.0"?>
<!-- Drawn by c2g's arm family (engine/src/robot/arm_family.cpp). -->
<robot name="arm-015">
  <link name="base_link"/>
  <joint name="shoulder" type="revolute">
    <parent link="base_link"/>
    <child link="link1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.07217" upper="2.83733" effort="10" velocity="2.0"/>
  </joint>
  <link name="link1">
    <collision>
      <origin xyz="0.107606 -0.00126713 0" rpy="0 1.5707963267948966 -0.0117751"/>
      <geometry><cylinder radius="0.0311916" length="0.215227"/></geometry>
    </collision>
  </link>
  <joint name="elbow" type="revolute">
    <parent link="link1"/>
    <child link="link2"/>
    <origin xyz="0.215212 -0.00253425 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.79274" upper="2.62681" effort="10" velocity="2.0"/>
  </joint>
  <link name="link2">
    <collision>
      <origin xyz="0.0929362 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.0261517" length="0.185872"/></geometry>
    </collision>
  </link>
  <joint name="wrist" type="revolute">
    <parent link="link2"/>
    <child link="link3"/>
    <origin xyz="0.185872 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.14159" upper="3.14159" effort="10" velocity="2.0"/>
  </joint>
  <link name="link3">
    <collision>
      <origin xyz="0.0229144 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.0261517" length="0.0458289"/></geometry>
    </collision>
  </link>
</robot>
