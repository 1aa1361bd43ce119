# arm-002: a 3-joint arm drawn by `c2g arms` (engine/src/robot/arm_family.cpp): column=0.0594207 column_r=0.0213891 half_range=2.01407 l1=0.25759 l2=0.222644 offset=0.00717611 r1=0.0096202 r2=0.0379123 reach=0.480334 tilt1=-0.278186 tilt2=-0.0556743 wrist=0 wrist_angle=0
urdf: arm-002.urdf
base_link: base_link
tip_link: link2
joints: [yaw, shoulder, elbow]
cmap: {cells: [32, 32, 32]}
base: [0.5, 0.5, 0.0]
table: {z: 0.0}
