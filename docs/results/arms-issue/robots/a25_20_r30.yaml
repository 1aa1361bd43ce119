# Issue 20's table: a two-link planar arm, links 0.25 / 0.20 m, radius 0.030 m.
kind: planar
base: [0.5, 0.5]
links:
  - {length: 0.25, radius: 0.030}
  - {length: 0.20, radius: 0.030}
joints:
  - {min: -3.14159265, max: 3.14159265}
  - {min: -3.14159265, max: 3.14159265}
cmap: {cells: [64, 64]}
