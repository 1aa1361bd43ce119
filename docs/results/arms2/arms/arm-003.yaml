# arm-003: a 2-joint arm drawn by `c2g arms` (engine/src/robot/arm_family.cpp): half_range=2.62015 l1=0.152442 l2=0.225304 offset=-0.00761879 r1=0.0233499 r2=0.0444387 reach=0.377937 wrist=0 wrist_angle=0
urdf: arm-003.urdf
base_link: base_link
tip_link: link2
joints: [shoulder, elbow]
cmap: {cells: [64, 64]}
base: [0.5, 0.5, 0.0]
