# arm-008: a 2-joint arm drawn by `c2g arms` (engine/src/robot/arm_family.cpp): half_range=2.44512 l1=0.244718 l2=0.245282 offset=-0.0115033 r1=0.0140575 r2=0.0339516 reach=0.49027 wrist=0 wrist_angle=0
urdf: arm-008.urdf
base_link: base_link
tip_link: link2
joints: [shoulder, elbow]
cmap: {cells: [64, 64]}
base: [0.5, 0.5, 0.0]
