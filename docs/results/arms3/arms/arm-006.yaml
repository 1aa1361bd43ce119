# arm-006: a 3-joint arm drawn by `c2g arms` (engine/src/robot/arm_family.cpp): column=0.0592883 column_r=0.0364353 half_range=1.99519 l1=0.228082 l2=0.227205 offset=-0.0215507 r1=0.0428044 r2=0.0260194 reach=0.491016 tilt1=-0.153531 tilt2=-0.279887 wrist=0.0347127 wrist_angle=0.176676
urdf: arm-006.urdf
base_link: base_link
tip_link: link3
joints: [yaw, shoulder, elbow]
fixed: {wrist: 0.176676}
cmap: {cells: [32, 32, 32]}
base: [0.5, 0.5, 0.0]
table: {z: 0.0}
