<?xml version="1.0"?>
<!-- Drawn by c2g's arm family (engine/src/robot/arm_family.cpp). -->
<robot name="arm-001">
  <link name="base_link"/>
  <joint name="shoulder" type="revolute">
    <parent link="base_link"/>
    <child link="link1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.07959" upper="2.35839" effort="10" velocity="2.0"/>
  </joint>
  <link name="link1">
    <collision>
      <origin xyz="0.079039 -0.00466059 0" rpy="0 1.5707963267948966 -0.0588975"/>
      <geometry><cylinder radius="0.022463" length="0.158353"/></geometry>
    </collision>
  </link>
  <joint name="elbow" type="revolute">
    <parent link="link1"/>
    <child link="link2"/>
    <origin xyz="0.158078 -0.00932118 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.67038" upper="2.67544" effort="10" velocity="2.0"/>
  </joint>
  <link name="link2">
    <collision>
      <origin xyz="0.12712 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.02603" length="0.254241"/></geometry>
    </collision>
  </link>
</robot>
