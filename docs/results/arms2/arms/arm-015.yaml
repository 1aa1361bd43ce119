# arm-015: a 2-joint arm drawn by `c2g arms` (engine/src/robot/arm_family.cpp): half_range=2.83226 l1=0.215212 l2=0.185872 offset=-0.00253425 r1=0.0311916 r2=0.0261517 reach=0.446928 wrist=0.0458289 wrist_angle=0.640174
urdf: arm-015.urdf
base_link: base_link
tip_link: link3
joints: [shoulder, elbow]
fixed: {wrist: 0.640174}
cmap: {cells: [64, 64]}
base: [0.5, 0.5, 0.0]
