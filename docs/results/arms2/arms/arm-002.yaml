# arm-002: a 2-joint arm drawn by `c2g arms` (engine/src/robot/arm_family.cpp): half_range=2.75209 l1=0.327976 l2=0.159855 offset=0.0339591 r1=0.00647664 r2=0.0415035 reach=0.489585 wrist=0 wrist_angle=0
urdf: arm-002.urdf
base_link: base_link
tip_link: link2
joints: [shoulder, elbow]
cmap: {cells: [64, 64]}
base: [0.5, 0.5, 0.0]
