# The paper's 2-link planar arm over a 1 m x 1 m overhead image (256 px at 1/256 m per pixel).
# Links of 0.25 m and 0.20 m reach 0.45 m from the centre, so obstacles anywhere in the picture matter;
# 15 mm capsules match a thin printed arm and leave narrow passages that a 4 mm pixel can close.
kind: planar
base: [0.5, 0.5]
links:
  - {length: 0.25, radius: 0.015}
  - {length: 0.20, radius: 0.015}
# Timing limits (rad/s, rad/s^2): a small desk arm's servos.
joints:
  - {min: -3.14159265, max: 3.14159265, max_velocity: 2.0, max_acceleration: 5.0}
  - {min: -3.14159265, max: 3.14159265, max_velocity: 2.5, max_acceleration: 6.0}
cmap: {cells: [64, 64]}
