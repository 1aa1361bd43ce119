# arm-010: a 2-joint arm drawn by `c2g arms` (engine/src/robot/arm_family.cpp): half_range=2.87712 l1=0.236051 l2=0.143776 offset=-0.00894896 r1=0.0180092 r2=0.0307981 reach=0.379997 wrist=0 wrist_angle=0
urdf: arm-010.urdf
base_link: base_link
tip_link: link2
joints: [shoulder, elbow]
cmap: {cells: [64, 64]}
base: [0.5, 0.5, 0.0]
