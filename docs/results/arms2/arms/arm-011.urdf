<?xml version="1.0"?>
<!-- Drawn by c2g's arm family (engine/src/robot/arm_family.cpp). -->
<robot name="arm-011">
  <link name="base_link"/>
  <joint name="shoulder" type="revolute">
    <parent link="base_link"/>
    <child link="link1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.65326" upper="2.58074" effort="10" velocity="2.0"/>
  </joint>
  <link name="link1">
    <collision>
      <origin xyz="0.112156 0.00246084 0" rpy="0 1.5707963267948966 0.0219378"/>
      <geometry><cylinder radius="0.0122037" length="0.224365"/></geometry>
    </collision>
  </link>
  <joint name="elbow" type="revolute">
    <parent link="link1"/>
    <child link="link2"/>
    <origin xyz="0.224311 0.00492168 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.41432" upper="2.47473" effort="10" velocity="2.0"/>
  </joint>
  <link name="link2">
    <collision>
      <origin xyz="0.132844 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.00544831" length="0.265689"/></geometry>
    </collision>
  </link>
</robot>
