# arm-003: a 3-joint arm drawn by `c2g arms` (engine/src/robot/arm_family.cpp): column=0.0732383 column_r=0.0334866 half_range=1.94758 l1=0.199662 l2=0.112048 offset=-0.0287949 r1=0.0251229 r2=0.0306383 reach=0.313776 tilt1=0 tilt2=0 wrist=0 wrist_angle=0
urdf: arm-003.urdf
base_link: base_link
tip_link: link2
joints: [yaw, shoulder, elbow]
cmap: {cells: [32, 32, 32]}
base: [0.5, 0.5, 0.0]
table: {z: 0.0}
