<?xml version="1.0"?>
<!-- Drawn by c2g's arm family (engine/src/robot/arm_family.cpp). -->
<robot name="arm-013">
  <link name="base_link"/>
  <joint name="shoulder" type="revolute">
    <parent link="base_link"/>
    <child link="link1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.4708" upper="2.80246" effort="10" velocity="2.0"/>
  </joint>
  <link name="link1">
    <collision>
      <origin xyz="0.0823363 0.00717176 0" rpy="0 1.5707963267948966 0.086884"/>
      <geometry><cylinder radius="0.0393615" length="0.165296"/></geometry>
    </collision>
  </link>
  <joint name="elbow" type="revolute">
    <parent link="link1"/>
    <child link="link2"/>
    <origin xyz="0.164673 0.0143435 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.87036" upper="2.6019" effort="10" velocity="2.0"/>
  </joint>
  <link name="link2">
    <collision>
      <origin xyz="0.063288 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.0306696" length="0.126576"/></geometry>
    </collision>
  </link>
</robot>
