# arm-007: a 2-joint arm drawn by `c2g arms` (engine/src/robot/arm_family.cpp): half_range=2.80258 l1=0.286876 l2=0.203124 offset=0.0202325 r1=0.0235071 r2=0.0293753 reach=0.490713 wrist=0 wrist_angle=0
urdf: arm-007.urdf
base_link: base_link
tip_link: link2
joints: [shoulder, elbow]
cmap: {cells: [64, 64]}
base: [0.5, 0.5, 0.0]
