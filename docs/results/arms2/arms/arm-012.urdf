<?xml version="1.0"?>
<!-- Drawn by c2g's arm family (engine/src/robot/arm_family.cpp). -->
<robot name="arm-012">
  <link name="base_link"/>
  <joint name="shoulder" type="revolute">
    <parent link="base_link"/>
    <child link="link1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.51887" upper="2.90813" effort="10" velocity="2.0"/>
  </joint>
  <link name="link1">
    <collision>
      <origin xyz="0.129688 0.0150376 0" rpy="0 1.5707963267948966 0.115437"/>
      <geometry><cylinder radius="0.032332" length="0.261114"/></geometry>
    </collision>
  </link>
  <joint name="elbow" type="revolute">
    <parent link="link1"/>
    <child link="link2"/>
    <origin xyz="0.259376 0.0300752 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.76709" upper="2.49876" effort="10" velocity="2.0"/>
  </joint>
  <link name="link2">
    <collision>
      <origin xyz="0.10386 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.0267576" length="0.20772"/></geometry>
    </collision>
  </link>
</robot>
