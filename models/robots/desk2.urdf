<?xml version="1.0"?>
<!-- A two-joint arm turning about vertical axes in the z = 0 plane: planar2 as a URDF (links of 0.25 m and 0.20 m,
     cylinders of radius 15 mm, so their capsules are planar2's). Written by hand for c2g; primitive shapes only. -->
<robot name="desk2">
  <link name="base_link"/>
  <joint name="shoulder" type="revolute">
    <parent link="base_link"/>
    <child link="upper_arm"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.14159265" upper="3.14159265" effort="10" velocity="2.0"/>
  </joint>
  <link name="upper_arm">
    <collision>
      <origin xyz="0.125 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.015" length="0.25"/></geometry>
    </collision>
  </link>
  <joint name="elbow" type="revolute">
    <parent link="upper_arm"/>
    <child link="forearm"/>
    <origin xyz="0.25 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.14159265" upper="3.14159265" effort="10" velocity="2.5"/>
  </joint>
  <link name="forearm">
    <collision>
      <origin xyz="0.1 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.015" length="0.20"/></geometry>
    </collision>
  </link>
</robot>
