# arm-009: a 2-joint arm drawn by `c2g arms` (engine/src/robot/arm_family.cpp): half_range=2.59235 l1=0.184772 l2=0.123749 offset=-0.00524365 r1=0.0379473 r2=0.0323153 reach=0.308595 wrist=0 wrist_angle=0
urdf: arm-009.urdf
base_link: base_link
tip_link: link2
joints: [shoulder, elbow]
cmap: {cells: [64, 64]}
base: [0.5, 0.5, 0.0]
