# arm-013: a 2-joint arm drawn by `c2g arms` (engine/src/robot/arm_family.cpp): half_range=2.68638 l1=0.164673 l2=0.126576 offset=0.0143435 r1=0.0393615 r2=0.0306696 reach=0.291872 wrist=0 wrist_angle=0
urdf: arm-013.urdf
base_link: base_link
tip_link: link2
joints: [shoulder, elbow]
cmap: {cells: [64, 64]}
base: [0.5, 0.5, 0.0]
