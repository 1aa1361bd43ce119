# arm-001: a 2-joint arm drawn by `c2g arms` (engine/src/robot/arm_family.cpp): half_range=2.69595 l1=0.158078 l2=0.254241 offset=-0.00932118 r1=0.022463 r2=0.02603 reach=0.412593 wrist=0 wrist_angle=0
urdf: arm-001.urdf
base_link: base_link
tip_link: link2
joints: [shoulder, elbow]
cmap: {cells: [64, 64]}
base: [0.5, 0.5, 0.0]
