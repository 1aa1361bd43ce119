<?xml version="1.0"?>
<!-- Drawn by c2g's arm family (engine/src/robot/arm_family.cpp). -->
<robot name="arm-002">
  <link name="base_link"/>
  <joint name="shoulder" type="revolute">
    <parent link="base_link"/>
    <child link="link1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.08847" upper="2.7225" effort="10" velocity="2.0"/>
  </joint>
  <link name="link1">
    <collision>
      <origin xyz="0.163988 0.0169796 0" rpy="0 1.5707963267948966 0.103174"/>
      <geometry><cylinder radius="0.00647664" length="0.329729"/></geometry>
    </collision>
  </link>
  <joint name="elbow" type="revolute">
    <parent link="link1"/>
    <child link="link2"/>
    <origin xyz="0.327976 0.0339591 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.73012" upper="2.46729" effort="10" velocity="2.0"/>
  </joint>
  <link name="link2">
    <collision>
      <origin xyz="0.0799277 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.0415035" length="0.159855"/></geometry>
    </collision>
  </link>
</robot>
