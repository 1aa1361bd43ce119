# Issue 20's table: a two-link planar arm, links 0.30 / 0.15 m, radius 0.015 m.
kind: planar
base: [0.5, 0.5]
links:
  - {length: 0.30, radius: 0.015}
  - {length: 0.15, radius: 0.015}
joints:
  - {min: -3.14159265, max: 3.14159265}
  - {min: -3.14159265, max: 3.14159265}
cmap: {cells: [64, 64]}
