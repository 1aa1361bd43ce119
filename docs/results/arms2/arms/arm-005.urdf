<?xml version="1.0"?>
<!-- Drawn by c2g's arm family (engine/src/robot/arm_family.cpp). -->
<robot name="arm-005">
  <link name="base_link"/>
  <joint name="shoulder" type="revolute">
    <parent link="base_link"/>
    <child link="link1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.26635" upper="2.72079" effort="10" velocity="2.0"/>
  </joint>
  <link name="link1">
    <collision>
      <origin xyz="0.0995652 0.0147218 0" rpy="0 1.5707963267948966 0.146797"/>
      <geometry><cylinder radius="0.00916825" length="0.201295"/></geometry>
    </collision>
  </link>
  <joint name="elbow" type="revolute">
    <parent link="link1"/>
    <child link="link2"/>
    <origin xyz="0.19913 0.0294436 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.40287" upper="2.82111" effort="10" velocity="2.0"/>
  </joint>
  <link name="link2">
    <collision>
      <origin xyz="0.123525 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.0175615" length="0.24705"/></geometry>
    </collision>
  </link>
</robot>
