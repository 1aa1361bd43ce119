# arm-012: a 2-joint arm drawn by `c2g arms` (engine/src/robot/arm_family.cpp): half_range=2.67321 l1=0.259376 l2=0.20772 offset=0.0300752 r1=0.032332 r2=0.0267576 reach=0.468834 wrist=0 wrist_angle=0
urdf: arm-012.urdf
base_link: base_link
tip_link: link2
joints: [shoulder, elbow]
cmap: {cells: [64, 64]}
base: [0.5, 0.5, 0.0]
