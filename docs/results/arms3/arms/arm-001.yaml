# arm-001: a 3-joint arm drawn by `c2g arms` (engine/src/robot/arm_family.cpp): column=0.186463 column_r=0.0254437 half_range=1.99285 l1=0.286373 l2=0.168801 offset=-0.0276848 r1=0.0232913 r2=0.0426048 reach=0.456509 tilt1=-0.245778 tilt2=0.100895 wrist=0 wrist_angle=0
urdf: arm-001.urdf
base_link: base_link
tip_link: link2
joints: [yaw, shoulder, elbow]
cmap: {cells: [32, 32, 32]}
base: [0.5, 0.5, 0.0]
table: {z: 0.0}
