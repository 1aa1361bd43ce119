# arm-008: a 3-joint arm drawn by `c2g arms` (engine/src/robot/arm_family.cpp): column=0.092146 column_r=0.0225017 half_range=1.98448 l1=0.157486 l2=0.231978 offset=0.022202 r1=0.0428002 r2=0.00734512 reach=0.391021 tilt1=0 tilt2=0 wrist=0 wrist_angle=0
urdf: arm-008.urdf
base_link: base_link
tip_link: link2
joints: [yaw, shoulder, elbow]
cmap: {cells: [32, 32, 32]}
base: [0.5, 0.5, 0.0]
table: {z: 0.0}
