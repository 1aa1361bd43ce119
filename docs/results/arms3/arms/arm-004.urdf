<?xml version="1.0"?>
<!-- Drawn by c2g's arm family (engine/src/robot/arm_family.cpp). -->
<robot name="arm-004">
  <link name="base_link">
    <collision>
      <origin xyz="0 0 0.0781629" rpy="0 0 0"/>
      <geometry><cylinder radius="0.0336116" length="0.156326"/></geometry>
    </collision>
  </link>
  <joint name="yaw" type="revolute">
    <parent link="base_link"/>
    <child link="turret"/>
    <origin xyz="0 0 0.156326" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.31485" upper="2.79204" effort="10" velocity="2.0"/>
  </joint>
  <link name="turret"/>
  <joint name="shoulder" type="revolute">
    <parent link="turret"/>
    <child link="link1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-0.438474" upper="1.42073" effort="10" velocity="2.0"/>
  </joint>
  <link name="link1">
    <collision>
      <origin xyz="0.148962 0.00459667 0" rpy="0 1.5707963267948966 0.0308483"/>
      <geometry><cylinder radius="0.00693019" length="0.298065"/></geometry>
    </collision>
  </link>
  <joint name="elbow" type="revolute">
    <parent link="link1"/>
    <child link="link2"/>
    <origin xyz="0.297924 0.00919334 0" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-2.22165" upper="2.08594" effort="10" velocity="2.0"/>
  </joint>
  <link name="link2">
    <collision>
      <origin xyz="0.0593467 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.0210017" length="0.118693"/></geometry>
    </collision>
  </link>
</robot>
