format: c2g-hof-1
robot_kind: arm3
cells: [32, 32, 32]
limits:
  - [-3.1415926500000002, 3.1415926500000002]
  - [-0.34999999999999998, 1.5707963]
  - [-2.6000000000000001, 2.6000000000000001]
value_scale: 2.23399687
hidden: 128
layers: 3
trunk: 32
branch: 64
latent: 256
goal_head: first_layer
goal_hidden: 64
training:
  steps: 5585
  batch: 16
  points: 512
  seed: 2
  val_seed: 900002
  lr: 0.001
  clearance_penalty: 0.5
  image_side: 128
  narrow_share: 0.5
  shapes: rects
  seconds: 1980.55
  final_train_loss: 0.0040846
  final_val_loss: 0.00241799
