#pragma once
// Training of the c2g-HOF network (LibTorch, CPU or CUDA when present; the only code that links LibTorch). The model
// directory it writes (c2g/learning/hof_spec.hpp) holds model.yaml and weights.safetensors, read by LearnedModel::load.
#include <cstdint>
#include <string>
#include <vector>

#include "c2g/learning/dataset.hpp"
#include "c2g/learning/hof_spec.hpp"
#include "c2g/robot/robot_model.hpp"

namespace c2g {

struct TrainOptions {
  std::string robot_path;  // the robot to train for, or, with arm_joints, only where no arm is drawn (unused)
  // > 0: a model for every arm of this joint count (models/joints-2, models/joints-3): each sample is drawn on one of
  // `arms` arms of arm_family.hpp's training ranges (stream `seed`), validation on 16 arms of the stream `val_seed`.
  int arm_joints = 0;
  int arms = 256;
  std::string init_dir;  // start from this model's weights (its architecture replaces `arch`)
  std::string out_dir;
  int steps = 20000;
  int batch = 16;
  double lr = 1e-3;
  double generator_lr_scale = 0.05;  // learning-rate factor of the layer that generates the MLP weights
  std::uint64_t seed = 1;            // training stream
  std::uint64_t val_seed = 900001;   // held-out workspaces, never used for training
  int val_samples = 64;
  int threads = 2;
  int eval_every = 250;
  int checkpoint_every = 500;
  double time_limit_min = 0;  // stop (and save) after this many minutes; 0 = no limit
  bool resume = false;
  bool overfit_one = false;  // every step uses sample 0 (tests)
  bool progress = true;
  DatasetOptions data;
  HofArchitecture arch;
};

struct TrainReport {
  int steps = 0;
  double first_loss = 0, final_loss = 0, val_loss = 0;
  double seconds = 0;
  std::vector<std::pair<int, double>> train_curve, val_curve;
};

TrainReport train_hof(const TrainOptions& opt);
// Converts dir/weights.pt (the LibTorch archive of models before weights.safetensors) into dir/weights.safetensors.
void convert_torch_weights(const std::string& dir, const RobotModel& robot);

}  // namespace c2g
