<?xml version="1.0"?>
<!-- Drawn by c2g's arm family (engine/src/robot/arm_family.cpp). -->
<robot name="arm-006">
  <link name="base_link"/>
  <joint name="shoulder" type="revolute">
    <parent link="base_link"/>
    <child link="link1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.66611" upper="3.00533" effort="10" velocity="2.0"/>
  </joint>
  <link name="link1">
    <collision>
      <origin xyz="0.0618642 0.00972757 0" rpy="0 1.5707963267948966 0.155964"/>
      <geometry><cylinder radius="0.0171199" length="0.125249"/></geometry>
    </collision>
  </link>
  <joint name="elbow" type="revolute">
    <parent link="link1"/>
    <child link="link2"/>
    <origin xyz="0.123728 0.0194551 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.55941" upper="2.32821" effort="10" velocity="2.0"/>
  </joint>
  <link name="link2">
    <collision>
      <origin xyz="0.0558477 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.02045" length="0.111695"/></geometry>
    </collision>
  </link>
  <joint name="wrist" type="revolute">
    <parent link="link2"/>
    <child link="link3"/>
    <origin xyz="0.111695 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.14159" upper="3.14159" effort="10" velocity="2.0"/>
  </joint>
  <link name="link3">
    <collision>
      <origin xyz="0.0461709 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.02045" length="0.0923418"/></geometry>
    </collision>
  </link>
</robot>
