# arm-014: a 2-joint arm drawn by `c2g arms` (engine/src/robot/arm_family.cpp): half_range=2.31013 l1=0.256011 l2=0.146045 offset=-0.0234385 r1=0.030285 r2=0.0205767 reach=0.491071 wrist=0.0879436 wrist_angle=-0.881954
urdf: arm-014.urdf
base_link: base_link
tip_link: link3
joints: [shoulder, elbow]
fixed: {wrist: -0.881954}
cmap: {cells: [64, 64]}
base: [0.5, 0.5, 0.0]
