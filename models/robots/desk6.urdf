<?xml version="1.0"?>
<!-- A six-joint arm on a 10 cm column standing on a table: yaw, shoulder pitch, elbow pitch, then a three-joint wrist
     and a tool. Written by hand for c2g; primitive shapes and one mesh (the forearm, meshes/forearm.stl, written by
     meshes/make_forearm_stl.py). Pitch axes point along -y so that a positive angle lifts the arm, as arm3's do. -->
<robot name="desk6">
  <link name="base_link">
    <collision>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <geometry><cylinder radius="0.03" length="0.10"/></geometry>
    </collision>
  </link>
  <joint name="shoulder_pan" type="revolute">
    <parent link="base_link"/>
    <child link="shoulder_link"/>
    <origin xyz="0 0 0.10" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.14159265" upper="3.14159265" effort="20" velocity="1.5"/>
  </joint>
  <link name="shoulder_link"/>
  <joint name="shoulder_lift" type="revolute">
    <parent link="shoulder_link"/>
    <child link="upper_arm"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-0.35" upper="1.5707963" effort="20" velocity="1.5"/>
  </joint>
  <link name="upper_arm">
    <collision>
      <origin xyz="0.125 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.02" length="0.25"/></geometry>
    </collision>
  </link>
  <joint name="elbow" type="revolute">
    <parent link="upper_arm"/>
    <child link="forearm"/>
    <origin xyz="0.25 0 0" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-2.6" upper="2.6" effort="15" velocity="2.0"/>
  </joint>
  <link name="forearm">
    <collision>
      <geometry><mesh filename="package://robots/meshes/forearm.stl"/></geometry>
    </collision>
  </link>
  <joint name="wrist_1" type="revolute">
    <parent link="forearm"/>
    <child link="wrist_1_link"/>
    <origin xyz="0.20 0 0" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-3.14159265" upper="3.14159265" effort="5" velocity="3.0"/>
  </joint>
  <link name="wrist_1_link">
    <collision><geometry><sphere radius="0.025"/></geometry></collision>
  </link>
  <joint name="wrist_2" type="revolute">
    <parent link="wrist_1_link"/>
    <child link="wrist_2_link"/>
    <origin xyz="0.03 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.14159265" upper="3.14159265" effort="5" velocity="3.0"/>
  </joint>
  <link name="wrist_2_link">
    <collision>
      <origin xyz="0.02 0 0" rpy="0 0 0"/>
      <geometry><box size="0.04 0.03 0.03"/></geometry>
    </collision>
  </link>
  <joint name="wrist_3" type="revolute">
    <parent link="wrist_2_link"/>
    <child link="tool0"/>
    <origin xyz="0.04 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3.14159265" upper="3.14159265" effort="5" velocity="3.0"/>
  </joint>
  <link name="tool0">
    <collision>
      <origin xyz="0.02 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.01" length="0.04"/></geometry>
    </collision>
  </link>
</robot>
