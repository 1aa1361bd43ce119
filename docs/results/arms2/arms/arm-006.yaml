# arm-006: a 2-joint arm drawn by `c2g arms` (engine/src/robot/arm_family.cpp): half_range=2.63976 l1=0.123728 l2=0.111695 offset=0.0194551 r1=0.0171199 r2=0.02045 reach=0.329286 wrist=0.0923418 wrist_angle=-0.343573
urdf: arm-006.urdf
base_link: base_link
tip_link: link3
joints: [shoulder, elbow]
fixed: {wrist: -0.343573}
cmap: {cells: [64, 64]}
base: [0.5, 0.5, 0.0]
