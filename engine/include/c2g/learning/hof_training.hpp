#pragma once
// Training of the c2g-HOF network (LibTorch, CPU or CUDA when present). The model directory it writes holds
// model.yaml (architecture, robot, data settings) and weights.pt (named tensors), read by LearnedModel::load.
#include <cstdint>
#include <string>
#include <vector>

#include "c2g/learning/dataset.hpp"

namespace c2g {

struct HofArchitecture {
  int hidden = 128;  // c2g MLP width (paper: 128)
  int layers = 3;    // c2g MLP hidden layers (paper: 3)
  int trunk = 32;    // C-map encoder channels
  int branch = 64;   // goal branch channels
  int latent = 256;  // width of the layer that generates the weights
  // "full": the goal-conditioned head generates every weight of the c2g MLP (a multi-megabyte GEMV per goal).
  // "first_layer": the workspace code generates every weight once per workspace and a small goal head generates an
  // offset of the first layer only (the paper's public code generates only the first layer): microseconds a goal.
  std::string goal_head = "full";
  int goal_hidden = 64;  // width of the first_layer goal head
};

struct TrainOptions {
  std::string robot_path;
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

}  // namespace c2g
