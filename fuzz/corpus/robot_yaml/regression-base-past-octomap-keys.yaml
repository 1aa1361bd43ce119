kind: arm3
base: [4000.0, 0.5, 0.0]
column: {length: 0.1, radius: 0.03}
links:
  - {length: 0.25, radius: 0.02}
  - {length: 0.20, radius: 0.02}
joints:
  - {min: -3.14159265, max: 3.14159265, max_velocity: 1.5, max_acceleration: 3.0}
  - {min: -0.35, max: 1.5707963, max_velocity: 1.5, max_acceleration: 3.0}
  - {min: -2.6, max: 2.6, max_velocity: 2.0, max_acceleration: 4.0}
cmap: {cells: [32, 32, 32]}
table: {z: 0.0}
