# arm-000: a 2-joint arm drawn by `c2g arms` (engine/src/robot/arm_family.cpp): half_range=2.72454 l1=0.259284 l2=0.230716 offset=0.0103323 r1=0.0185277 r2=0.0370762 reach=0.490206 wrist=0 wrist_angle=0
urdf: arm-000.urdf
base_link: base_link
tip_link: link2
joints: [shoulder, elbow]
cmap: {cells: [64, 64]}
base: [0.5, 0.5, 0.0]
