format: c2g-hof-1
robot_kind: planar
cells: [64, 64]
limits:
  - [-3.1415926500000002, 3.1415926500000002]
  - [-3.1415926500000002, 3.1415926500000002]
value_scale: 3.14159274
hidden: 128
layers: 3
trunk: 32
branch: 64
latent: 64
training:
  steps: 28662
  batch: 16
  points: 512
  seed: 1
  val_seed: 900001
  lr: 0.001
  clearance_penalty: 0.5
  image_side: 128
  narrow_share: 0.5
  seconds: 3000.11
  final_train_loss: 0.00342674
  final_val_loss: 0.00447745
