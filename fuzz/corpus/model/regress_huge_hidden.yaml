format: c2g-hof-1
robot_kind: planar
cells: [64, 64]
limits:
  - [-3.1415926500000002, 3.1415926500000002]
  - [-3.1415926500000002, 3.1415926500000002]
value_scale: 3.14159274
hidden: 1000000
layers: 3
trunk: 32
branch: 64
latent: 64
goal_head: first_layer
goal_hidden: 64
training:
  steps: 19135
  batch: 16
  points: 512
  seed: 1
  val_seed: 900001
  lr: 0.001
  clearance_penalty: 0.5
  image_side: 128
  narrow_share: 0.5
  shapes: mixed
  seconds: 3121.41
  final_train_loss: 0.00871685
  final_val_loss: 0.00842337
