# arm-005: a 2-joint arm drawn by `c2g arms` (engine/src/robot/arm_family.cpp): half_range=2.55278 l1=0.19913 l2=0.24705 offset=0.0294436 r1=0.00916825 r2=0.0175615 reach=0.448346 wrist=0 wrist_angle=0
urdf: arm-005.urdf
base_link: base_link
tip_link: link2
joints: [shoulder, elbow]
cmap: {cells: [64, 64]}
base: [0.5, 0.5, 0.0]
