# arm-011: a 2-joint arm drawn by `c2g arms` (engine/src/robot/arm_family.cpp): half_range=2.53076 l1=0.224311 l2=0.265689 offset=0.00492168 r1=0.0122037 r2=0.00544831 reach=0.490054 wrist=0 wrist_angle=0
urdf: arm-011.urdf
base_link: base_link
tip_link: link2
joints: [shoulder, elbow]
cmap: {cells: [64, 64]}
base: [0.5, 0.5, 0.0]
