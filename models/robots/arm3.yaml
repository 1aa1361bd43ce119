# A 3-joint arm (yaw, shoulder pitch, elbow pitch) on a 10 cm column in the middle of a 1 m x 1 m table.
# Shoulder pitch from -0.35 rad (reaching down to the table) to pi/2 (straight up); the elbow folds +-2.6 rad,
# enough to reach over boxes and to fold back towards the column (self-collision is checked).
kind: arm3
base: [0.5, 0.5, 0.0]
column: {length: 0.1, radius: 0.03}
links:
  - {length: 0.25, radius: 0.02}
  - {length: 0.20, radius: 0.02}
# Timing limits (rad/s, rad/s^2).
joints:
  - {min: -3.14159265, max: 3.14159265, max_velocity: 1.5, max_acceleration: 3.0}
  - {min: -0.35, max: 1.5707963, max_velocity: 1.5, max_acceleration: 3.0}
  - {min: -2.6, max: 2.6, max_velocity: 2.0, max_acceleration: 4.0}
cmap: {cells: [32, 32, 32]}
table: {z: 0.0}
