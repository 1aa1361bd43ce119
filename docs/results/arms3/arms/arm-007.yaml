# arm-007: a 3-joint arm drawn by `c2g arms` (engine/src/robot/arm_family.cpp): column=0.0591238 column_r=0.0409145 half_range=2.10213 l1=0.185782 l2=0.263585 offset=-0.0117808 r1=0.0102849 r2=0.00596789 reach=0.490373 tilt1=0 tilt2=0 wrist=0.0406332 wrist_angle=-0.0789728
urdf: arm-007.urdf
base_link: base_link
tip_link: link3
joints: [yaw, shoulder, elbow]
fixed: {wrist: -0.0789728}
cmap: {cells: [32, 32, 32]}
base: [0.5, 0.5, 0.0]
table: {z: 0.0}
