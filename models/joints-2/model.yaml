format: c2g-hof-1
robot_kind: any
cells: [64, 64]
hidden: 128
layers: 3
trunk: 32
branch: 64
latent: 64
goal_head: first_layer
goal_hidden: 64
training:
  steps: 22015
  batch: 16
  points: 512
  seed: 11
  val_seed: 900011
  lr: 0.0005
  clearance_penalty: 0.5
  image_side: 128
  narrow_share: 0.5
  shapes: mixed
  arm_joints: 2
  arms: 256
  init: models/planar2
  seconds: 4200.39
  final_train_loss: 0.0138539
  final_val_loss: 0.00816424
