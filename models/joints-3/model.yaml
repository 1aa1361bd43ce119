format: c2g-hof-1
robot_kind: any
cells: [32, 32, 32]
hidden: 128
layers: 3
trunk: 32
branch: 64
latent: 256
goal_head: first_layer
goal_hidden: 64
training:
  steps: 11150
  batch: 16
  points: 512
  seed: 12
  val_seed: 900012
  lr: 0.0005
  clearance_penalty: 0.5
  image_side: 128
  narrow_share: 0.5
  shapes: mixed
  arm_joints: 3
  arms: 64
  init: models/arm3
  seconds: 4200.38
  final_train_loss: 0.00448213
  final_val_loss: 0.00445265
