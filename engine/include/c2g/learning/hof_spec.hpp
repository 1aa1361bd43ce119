#pragma once
// The c2g-HOF network's architecture and its model directory (models/<name>/): model.yaml (architecture, robot,
// training settings) and weights.safetensors (named float32 tensors). Shared by the Eigen evaluator on the query path
// (learned_model.hpp) and the LibTorch trainer (training/), which alone links LibTorch.
#include <string>
#include <vector>

#include "c2g/robot/robot_model.hpp"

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

// The network's layers (both implementations build the same ones from it):
// trunk:  C-map -> conv 3^d (1 -> trunk/2) -> conv stride 2 (-> trunk) -> conv stride 2 (-> trunk), ReLU after each
// branch: [features (+ goal-distance channel, full head)] -> conv (-> branch) -> conv s2 -> conv s2, ReLU after each
// fc1:    flattened branch output (+ normalised goal, full head) -> latent, ReLU
// fc2:    latent -> the c2g MLP's parameters, added to the shared `base`
// first_layer head: goal1 ([code, goal] -> goal_hidden, ReLU), fc2_goal (-> first-layer offset)
// robot_kind of a model that serves every arm of its joint count (models/joints-2, models/joints-3, trained on arm_family.hpp's arms):
// its joint limits and value scale are the robot's own, not the model's.
inline constexpr const char* kAnyArm = "any";

struct HofSpec {
  std::string robot_kind;  // a RobotModel::kind(), or kAnyArm
  std::vector<int> cells;
  std::vector<JointLimit> limits;
  HofArchitecture arch;
  float value_scale = 1;  // labels are divided by this (radians per normalised unit)
  int dims() const { return static_cast<int>(cells.size()); }
  int mlp_inputs() const { return 2 * dims(); }
  long mlp_params() const;
  long first_layer_params() const { return (mlp_inputs() + 1) * arch.hidden; }
  bool first_layer_head() const { return arch.goal_head == "first_layer"; }
  bool any_arm() const { return robot_kind == kAnyArm; }
};

// The unit of the learned cost-to-go for joints with these limits (radians): their mean half-range, so that one
// normalised unit is pi for +-pi joints.
float hof_value_scale(const std::vector<JointLimit>& limits);

inline constexpr const char* kHofWeightsFile = "weights.safetensors";

// The spec of a model for this robot; with any_arm, for every arm of its joint count and C-map cells.
HofSpec make_hof_spec(const RobotModel& robot, const HofArchitecture& arch, bool any_arm = false);
// model.yaml's network part (format, robot, cells, limits, architecture).
std::string hof_spec_yaml(const HofSpec& spec);
// Reads and validates dir/model.yaml against the robot (for an any-arm model: its joint count and C-map cells); throws
// InputError naming the key or the mismatch. Every size is bounded before anyone allocates a network of it: a model
// file is outside input too.
HofSpec read_hof_spec(const std::string& dir, const RobotModel& robot);
// The architecture alone (to train a model of another robot from these weights).
HofArchitecture read_hof_architecture(const std::string& dir);

}  // namespace c2g
