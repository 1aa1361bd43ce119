<?xml version="1.0"?>
<!-- Drawn by c2g's arm family (engine/src/robot/arm_family.cpp). -->
<robot name="arm-008">
  <link name="base_link">
    <collision>
      <origin xyz="0 0 0.046073" rpy="0 0 0"/>
      <geometry><cylinder radius="0.0225017" length="0.092146"/></geometry>
    </collision>
  </link>
  <joint name="yaw" type="revolute">
    <parent link="base_link"/>
    <child link="turret"/>
    <origin xyz="0 0 0.092146" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.99905" upper="2.69558" effort="10" velocity="2.0"/>
  </joint>
  <link name="turret"/>
  <joint name="shoulder" type="revolute">
    <parent link="turret"/>
    <child link="link1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-0.301294" upper="1.48601" effort="10" velocity="2.0"/>
  </joint>
  <link name="link1">
    <collision>
      <origin xyz="0.078743 0.011101 0" rpy="0 1.5707963267948966 0.140055"/>
      <geometry><cylinder radius="0.0428002" length="0.159043"/></geometry>
    </collision>
  </link>
  <joint name="elbow" type="revolute">
    <parent link="link1"/>
    <child link="link2"/>
    <origin xyz="0.157486 0.022202 0" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-2.51272" upper="1.91226" effort="10" velocity="2.0"/>
  </joint>
  <link name="link2">
    <collision>
      <origin xyz="0.115989 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.00734512" length="0.231978"/></geometry>
    </collision>
  </link>
</robot>
