#pragma once
// The c2g-HOF network in LibTorch, for training (the layers of c2g/learning/hof_spec.hpp; the query path evaluates
// the same network in Eigen, engine/src/learning/hof_eigen.cpp). Private to training/ and its tests.
#include <torch/torch.h>

#include <string>
#include <vector>

#include "c2g/learning/hof_spec.hpp"
#include "c2g/robot/robot_model.hpp"

namespace c2g {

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

// Writes dir/model.yaml (the spec and extra_yaml) and dir/weights.safetensors.
void save_hof(const HofNet& net, const std::string& dir, const std::string& extra_yaml);
// The network of a model directory (model.yaml + weights.safetensors), for fine-tuning and the equality tests.
HofNet load_hof(const std::string& dir, const RobotModel& robot);
// Copies dir/weights.safetensors into `net` (every shape checked): fine-tuning from another robot's model.
void load_weights(HofNet& net, const std::string& dir);

// Normalised joint coordinates in [-1, 1].
torch::Tensor normalise(const HofSpec& spec, const torch::Tensor& q);

}  // namespace c2g
