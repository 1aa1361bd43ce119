<?xml version="1.0"?>
<!-- Drawn by c2g's arm family (engine/src/robot/arm_family.cpp). -->
<robot name="arm-010">
  <link name="base_link"/>
  <joint name="shoulder" type="revolute">
    <parent link="base_link"/>
    <child link="link1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.05448" upper="2.95519" effort="10" velocity="2.0"/>
  </joint>
  <link name="link1">
    <collision>
      <origin xyz="0.118026 -0.00447448 0" rpy="0 1.5707963267948966 -0.037893"/>
      <geometry><cylinder radius="0.0180092" length="0.236221"/></geometry>
    </collision>
  </link>
  <joint name="elbow" type="revolute">
    <parent link="link1"/>
    <child link="link2"/>
    <origin xyz="0.236051 -0.00894896 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.87241" upper="2.62641" effort="10" velocity="2.0"/>
  </joint>
  <link name="link2">
    <collision>
      <origin xyz="0.0718881 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.0307981" length="0.143776"/></geometry>
    </collision>
  </link>
</robot>
