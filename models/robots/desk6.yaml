# desk6.urdf planned on its first three joints (yaw, shoulder pitch, elbow pitch) in the middle of a 1 m x 1 m table;
# the wrist is held straight (wrist_1 0.0) and its links, the mesh forearm and the tool move with the elbow and are
# checked too. 3D workspaces: an extruded overhead image, a depth image or an OctoMap.
urdf: desk6.urdf
base_link: base_link
tip_link: tool0
joints: [shoulder_pan, shoulder_lift, elbow]
fixed: {wrist_1: 0.0, wrist_2: 0.0, wrist_3: 0.0}
cmap: {cells: [32, 32, 32]}
base: [0.5, 0.5, 0.0]
table: {z: 0.0}
# Velocity limits from the URDF's <limit velocity>; accelerations (rad/s^2) as MoveIt's joint_limits.yaml.
joint_limits: {shoulder_pan: {max_acceleration: 3.0}, shoulder_lift: {max_acceleration: 3.0}, elbow: {max_acceleration: 4.0}}
