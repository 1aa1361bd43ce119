# arm-004: a 3-joint arm drawn by `c2g arms` (engine/src/robot/arm_family.cpp): column=0.156326 column_r=0.0336116 half_range=1.87895 l1=0.297924 l2=0.118693 offset=0.00919334 r1=0.00693019 r2=0.0210017 reach=0.416759 tilt1=0 tilt2=0 wrist=0 wrist_angle=0
urdf: arm-004.urdf
base_link: base_link
tip_link: link2
joints: [yaw, shoulder, elbow]
cmap: {cells: [32, 32, 32]}
base: [0.5, 0.5, 0.0]
table: {z: 0.0}
