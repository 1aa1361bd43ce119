<?xml version="1.0"?>
<!-- Drawn by c2g's arm family (engine/src/robot/arm_family.cpp). -->
<robot name="arm-004">
  <link name="base_link"/>
  <joint name="shoulder" type="revolute">
    <parent link="base_link"/>
    <child link="link1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9442" upper="2.77593" effort="10" velocity="2.0"/>
  </joint>
  <link name="link1">
    <collision>
      <origin xyz="0.128859 -0.0025048 0" rpy="0 1.5707963267948966 -0.0194358"/>
      <geometry><cylinder radius="0.018825" length="0.257767"/></geometry>
    </collision>
  </link>
  <joint name="elbow" type="revolute">
    <parent link="link1"/>
    <child link="link2"/>
    <origin xyz="0.257719 -0.00500961 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.74361" upper="2.37227" effort="10" velocity="2.0"/>
  </joint>
  <link name="link2">
    <collision>
      <origin xyz="0.116141 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.0428034" length="0.232281"/></geometry>
    </collision>
  </link>
</robot>
