# arm-009: a 3-joint arm drawn by `c2g arms` (engine/src/robot/arm_family.cpp): column=0.0433941 column_r=0.0250466 half_range=2.08723 l1=0.168626 l2=0.225529 offset=0.0337713 r1=0.0142027 r2=0.0108578 reach=0.397503 tilt1=0 tilt2=0 wrist=0 wrist_angle=0
urdf: arm-009.urdf
base_link: base_link
tip_link: link2
joints: [yaw, shoulder, elbow]
cmap: {cells: [32, 32, 32]}
base: [0.5, 0.5, 0.0]
table: {z: 0.0}
