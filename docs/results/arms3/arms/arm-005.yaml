# arm-005: a 3-joint arm drawn by `c2g arms` (engine/src/robot/arm_family.cpp): column=0.0968715 column_r=0.0157775 half_range=2.0298 l1=0.268861 l2=0.145972 offset=-0.0157644 r1=0.043006 r2=0.0121895 reach=0.490462 tilt1=0.249156 tilt2=-0.0463015 wrist=0.0751663 wrist_angle=-0.0237146
urdf: arm-005.urdf
base_link: base_link
tip_link: link3
joints: [yaw, shoulder, elbow]
fixed: {wrist: -0.0237146}
cmap: {cells: [32, 32, 32]}
base: [0.5, 0.5, 0.0]
table: {z: 0.0}
