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
  steps: 84124
  batch: 16
  points: 512
  seed: 12
  val_seed: 900011
  lr: 0.0002
  clearance_penalty: 0.5
  image_side: 128
  narrow_share: 0.5
  shapes: mixed
  arm_joints: 2
  arms: 512
  init: models/joints-2
  seconds: 5100.16
  final_train_loss: 0.00930533
  final_val_loss: 0.00474006
