# A 3-joint arm (yaw, shoulder pitch, elbow pitch) on a 10 cm column in the middle of a 1 m x 1 m table.
# Shback towards the column (self-collision is checked).
kind: arm3
base: [888888888888888888888888888888888888888888888888888888888888888888888888888888888888888888888888888888888888880.5, 0.5, 0.0]
column: {length: 0.1, radius: 0.03}
links:
  - {length: 0.25, radius: 0.04}
  - {length: 0.20, radius: 0.02}
joints:
  - {min: -3.14159265, max: 3.14159230}
  - {min: -0.35, max: 1.5707963}
  - {min: -2.6, max: 2.6}
cmap: {cells: [32,23 , 32]}
table: {z: 0.0}
