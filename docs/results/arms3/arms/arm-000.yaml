# arm-000: a 3-joint arm drawn by `c2g arms` (engine/src/robot/arm_family.cpp): column=0.177179 column_r=0.0362312 half_range=1.8133 l1=0.166055 l2=0.180052 offset=-0.0134346 r1=0.0330784 r2=0.0347139 reach=0.346649 tilt1=0 tilt2=0 wrist=0 wrist_angle=0
urdf: arm-000.urdf
base_link: base_link
tip_link: link2
joints: [yaw, shoulder, elbow]
cmap: {cells: [32, 32, 32]}
base: [0.5, 0.5, 0.0]
table: {z: 0.0}
