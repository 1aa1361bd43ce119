# desk2.urdf planned on both joints over an overhead image (its axes are vertical, its links in z = 0), standing
# where planar2 stands. Its capsules are planar2's, so its C-maps are planar2's (tests/engine/test_urdf.cpp).
urdf: desk2.urdf
base_link: base_link
tip_link: forearm
joints: [shoulder, elbow]
cmap: {cells: [64, 64]}
base: [0.5, 0.5, 0.0]
# Velocity limits come from the URDF's <limit velocity>; accelerations (rad/s^2) as MoveIt's joint_limits.yaml.
joint_limits: {shoulder: {max_acceleration: 5.0}, elbow: {max_acceleration: 6.0}}
