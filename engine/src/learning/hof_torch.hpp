#pragma once
// The c2g-HOF network in LibTorch (private to the learning sources; include only from the two Torch TUs).
// trunk:  C-map -> features at 1/4 resolution (goal-independent, cached per workspace)
// branch: features + goal-distance channel -> pooled code; head: code + goal -> c2g MLP weights (base + delta)
#include <torch/torch.h>

#include <string>
#include <vector>

#include "c2g/learning/hof_training.hpp"
#include "c2g/robot/robot_model.hpp"

namespace c2g {

struct HofSpec {
  std::string robot_kind;
  std::vector<int> cells;
  std::vector<JointLimit> limits;
  HofArchitecture arch;
  float value_scale = 1;  // labels are divided by this (radians per normalised unit)
  int dims() const { return static_cast<int>(cells.size()); }
  int mlp_inputs() const { return 2 * dims(); }
  long mlp_params() const;
  long first_layer_params() const { return (mlp_inputs() + 1) * arch.hidden; }
  bool first_layer_head() const { return arch.goal_head == "first_layer"; }
};

class HofNetImpl : public torch::nn::Module {
 public:
  explicit HofNetImpl(const HofSpec& spec);
  torch::Tensor trunk_forward(const torch::Tensor& cmaps);                             // [B,1,n..] -> [B,C,r..]
  torch::Tensor weights(const torch::Tensor& features, const torch::Tensor& goals_n);  // -> [B,P]
  // first_layer head only: the goal-independent code [B,latent] and weights [B,P] of one workspace's features.
  std::pair<torch::Tensor, torch::Tensor> workspace_weights(const torch::Tensor& features);
  // first_layer head only: the first-layer offset [B,first_layer_params] for codes [B,latent] and goals [B,d].
  torch::Tensor goal_offset(const torch::Tensor& code, const torch::Tensor& goals_n);
  // Generated MLPs applied to features x [B,N,2d] -> [B,N] (normalised cost-to-go).
  torch::Tensor apply_mlp(const torch::Tensor& w, const torch::Tensor& x) const;
  const HofSpec& spec() const { return spec_; }

 private:
  torch::Tensor goal_map(const torch::Tensor& goals_n, int64_t batch);
  HofSpec spec_;
  torch::nn::Sequential trunk_{nullptr}, branch_{nullptr};
  torch::nn::Linear fc1_{nullptr}, fc2_{nullptr};
  torch::nn::Linear goal1_{nullptr}, goal2_{nullptr};  // first_layer head
  torch::Tensor base_;    // shared c2g MLP weights; the head generates a per-workspace offset
  torch::Tensor coords_;  // [d, r..] normalised centres of the trunk's cells
  int trunk_res_ = 0;
};
TORCH_MODULE(HofNet);

HofSpec make_hof_spec(const RobotModel& robot, const HofArchitecture& arch);
void save_hof(const HofNet& net, const std::string& dir, const std::string& extra_yaml);
// Normalised joint coordinates in [-1, 1].
torch::Tensor normalise(const HofSpec& spec, const torch::Tensor& q);

}  // namespace c2g
