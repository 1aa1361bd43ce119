# arm-004: a 2-joint arm drawn by `c2g arms` (engine/src/robot/arm_family.cpp): half_range=2.709 l1=0.257719 l2=0.232281 offset=-0.00500961 r1=0.018825 r2=0.0428034 reach=0.490049 wrist=0 wrist_angle=0
urdf: arm-004.urdf
base_link: base_link
tip_link: link2
joints: [shoulder, elbow]
cmap: {cells: [64, 64]}
base: [0.5, 0.5, 0.0]
