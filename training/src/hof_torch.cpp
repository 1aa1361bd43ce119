// The c2g-HOF network in LibTorch and its model files (training TU 1 of 2).
#include "hof_torch.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>

#include "c2g/common/safetensors.hpp"
#include "c2g/common/status.hpp"
#include "c2g/training/hof_training.hpp"

namespace c2g {

torch::Tensor normalise(const HofSpec& spec, const torch::Tensor& q) {
  std::vector<float> lo, span;
  for (const auto& l : spec.limits) {
    lo.push_back(static_cast<float>(l.min));
    span.push_back(static_cast<float>(l.max - l.min));
  }
  return 2 * (q - torch::tensor(lo)) / torch::tensor(span) - 1;
}

namespace {

torch::nn::AnyModule conv(int dims, int in, int out, int stride) {
  if (dims == 2)
    return torch::nn::AnyModule(torch::nn::Conv2d(torch::nn::Conv2dOptions(in, out, 3).stride(stride).padding(1)));
  return torch::nn::AnyModule(torch::nn::Conv3d(torch::nn::Conv3dOptions(in, out, 3).stride(stride).padding(1)));
}

}  // namespace

HofNetImpl::HofNetImpl(const HofSpec& spec) : spec_(spec) {
  const int d = spec.dims();
  const auto& a = spec.arch;
  for (int c : spec.cells)
    if (c % 16 != 0) throw InputError("the HOF encoder needs C-map cell counts divisible by 16");
  trunk_ = torch::nn::Sequential();
  trunk_->push_back(conv(d, 1, a.trunk / 2, 1));
  trunk_->push_back(torch::nn::ReLU());
  trunk_->push_back(conv(d, a.trunk / 2, a.trunk, 2));
  trunk_->push_back(torch::nn::ReLU());
  trunk_->push_back(conv(d, a.trunk, a.trunk, 2));
  trunk_->push_back(torch::nn::ReLU());
  branch_ = torch::nn::Sequential();
  // The full head sees the goal as an extra channel; the first_layer head's branch is goal-independent.
  const bool goal_channel = !spec.first_layer_head();
  branch_->push_back(conv(d, a.trunk + (goal_channel ? 1 : 0), a.branch, 1));
  branch_->push_back(torch::nn::ReLU());
  branch_->push_back(conv(d, a.branch, a.branch, 2));
  branch_->push_back(torch::nn::ReLU());
  branch_->push_back(conv(d, a.branch, a.branch, 2));
  branch_->push_back(torch::nn::ReLU());
  register_module("trunk", trunk_);
  register_module("branch", branch_);
  trunk_res_ = spec.cells[0] / 4;
  long flat = a.branch;
  for (int j = 0; j < d; ++j) flat *= spec.cells[static_cast<std::size_t>(j)] / 16;
  fc1_ = register_module("fc1", torch::nn::Linear(flat + (goal_channel ? d : 0), a.latent));
  fc2_ = register_module("fc2", torch::nn::Linear(a.latent, spec.mlp_params()));
  {
    torch::NoGradGuard ng;
    fc2_->weight.mul_(0.05);  // start close to the shared base function
    fc2_->bias.zero_();
  }
  if (spec.first_layer_head()) {
    if (a.goal_hidden <= 0) throw InputError("the goal head needs a positive width");
    goal1_ = register_module("goal1", torch::nn::Linear(a.latent + d, a.goal_hidden));
    // "fc2" prefix: the trainer gives every weight generator the generator learning rate.
    goal2_ = register_module("fc2_goal", torch::nn::Linear(a.goal_hidden, spec.first_layer_params()));
    torch::NoGradGuard ng;
    goal2_->weight.mul_(0.05);
    goal2_->bias.zero_();
  }
  // Base MLP: He initialisation of each layer, biases zero.
  std::vector<torch::Tensor> parts;
  const long h = a.hidden;
  long in = spec.mlp_inputs();
  for (int l = 0; l <= a.layers; ++l) {
    const long out = l == a.layers ? 1 : h;
    parts.push_back(torch::randn({out * in}) * std::sqrt((l == a.layers ? 1.0 : 2.0) / static_cast<double>(in)));
    parts.push_back(torch::zeros({out}));
    in = out;
  }
  base_ = register_parameter("base", torch::cat(parts));
  // Cell-centre coordinates of the trunk output, for the goal-distance channel.
  std::vector<torch::Tensor> axes;
  for (int j = 0; j < d; ++j) {
    const int r = spec.cells[static_cast<std::size_t>(j)] / 4;
    axes.push_back((torch::arange(r, torch::kFloat) * 2 + 1) / r - 1);
  }
  coords_ = torch::stack(torch::meshgrid(axes, "ij"));
}

torch::Tensor HofNetImpl::trunk_forward(const torch::Tensor& cmaps) { return trunk_->forward(cmaps); }

torch::Tensor HofNetImpl::goal_map(const torch::Tensor& goals_n, int64_t batch) {
  const int d = spec_.dims();
  std::vector<int64_t> shape{batch, d};
  for (int j = 0; j < d; ++j) shape.push_back(1);
  auto g = goals_n.reshape(shape);
  auto diff = coords_.unsqueeze(0).to(goals_n.device()) - g;
  return diff.pow(2).sum(1, true).sqrt() / std::sqrt(4.0 * d);
}

std::pair<torch::Tensor, torch::Tensor> HofNetImpl::workspace_weights(const torch::Tensor& features) {
  auto code = torch::relu(fc1_->forward(branch_->forward(features).flatten(1)));
  return {code, base_.unsqueeze(0) + fc2_->forward(code)};
}

torch::Tensor HofNetImpl::goal_offset(const torch::Tensor& code, const torch::Tensor& goals_n) {
  return goal2_->forward(torch::relu(goal1_->forward(torch::cat({code, goals_n}, 1))));
}

torch::Tensor HofNetImpl::weights(const torch::Tensor& features, const torch::Tensor& goals_n) {
  const int64_t b = features.size(0);
  if (spec_.first_layer_head()) {
    auto [code, w] = workspace_weights(features);
    auto offset = goal_offset(code, goals_n);
    return torch::cat(
        {w.narrow(1, 0, offset.size(1)) + offset, w.narrow(1, offset.size(1), w.size(1) - offset.size(1))}, 1);
  }
  auto x = torch::cat({features, goal_map(goals_n, b)}, 1);
  x = branch_->forward(x).flatten(1);
  x = torch::relu(fc1_->forward(torch::cat({x, goals_n}, 1)));
  return base_.unsqueeze(0) + fc2_->forward(x);
}

torch::Tensor HofNetImpl::apply_mlp(const torch::Tensor& w, const torch::Tensor& x) const {
  const int64_t b = w.size(0), h = spec_.arch.hidden;
  int64_t in = spec_.mlp_inputs(), off = 0;
  auto y = x;
  for (int l = 0; l <= spec_.arch.layers; ++l) {
    const int64_t out = l == spec_.arch.layers ? 1 : h;
    auto W = w.narrow(1, off, out * in).reshape({b, out, in});
    off += out * in;
    auto bias = w.narrow(1, off, out).reshape({b, 1, out});
    off += out;
    y = torch::baddbmm(bias, y, W.transpose(1, 2));
    if (l < spec_.arch.layers) y = torch::relu(y);
    in = out;
  }
  return y.squeeze(2);
}

namespace {

FloatTensor float_tensor(const torch::Tensor& tensor) {
  const torch::Tensor t = tensor.detach().to(torch::kCPU, torch::kFloat).contiguous();
  FloatTensor f;
  f.shape.assign(t.sizes().begin(), t.sizes().end());
  f.data.assign(t.data_ptr<float>(), t.data_ptr<float>() + t.numel());
  return f;
}

NamedTensors named_tensors(const HofNet& net) {
  NamedTensors out;
  for (const auto& p : net->named_parameters()) out.emplace(p.key(), float_tensor(p.value()));
  return out;
}

void copy_into(HofNet& net, const NamedTensors& tensors, const std::string& file) {
  torch::NoGradGuard ng;
  for (auto& p : net->named_parameters()) {
    const auto it = tensors.find(p.key());
    if (it == tensors.end()) throw InputError(file + ": missing tensor '" + p.key() + "'");
    if (std::vector<int64_t>(p.value().sizes().begin(), p.value().sizes().end()) != it->second.shape)
      throw InputError(file + ": tensor '" + p.key() + "' has the wrong shape for model.yaml");
    p.value().copy_(torch::from_blob(const_cast<float*>(it->second.data.data()), p.value().sizes(), torch::kFloat));
  }
}

}  // namespace

void save_hof(const HofNet& net, const std::string& dir, const std::string& extra_yaml) {
  std::filesystem::create_directories(dir);
  write_safetensors(dir + "/" + kHofWeightsFile, named_tensors(net));
  std::ofstream yaml(dir + "/model.yaml");
  yaml << hof_spec_yaml(net->spec()) << "\n" << extra_yaml;
}

void load_weights(HofNet& net, const std::string& dir) {
  const std::string file = dir + "/" + kHofWeightsFile;
  copy_into(net, read_safetensors(file), file);
}

HofNet load_hof(const std::string& dir, const RobotModel& robot) {
  HofNet net(read_hof_spec(dir, robot));
  load_weights(net, dir);
  return net;
}

void convert_torch_weights(const std::string& dir, const RobotModel& robot) {
  const std::string file = dir + "/weights.pt";
  HofNet net(read_hof_spec(dir, robot));
  NamedTensors old;
  try {
    torch::serialize::InputArchive archive;
    archive.load_from(file);
    for (const auto& p : net->named_parameters()) {
      torch::Tensor t;
      if (!archive.try_read(p.key(), t)) throw InputError(file + ": missing tensor '" + p.key() + "'");
      old.emplace(p.key(), float_tensor(t));
    }
  } catch (const c10::Error& e) {
    throw InputError(file + ": corrupt or unreadable weights: " + std::string(e.what_without_backtrace()));
  }
  copy_into(net, old, file);  // checks every shape against model.yaml
  write_safetensors(dir + "/" + kHofWeightsFile, old);
}

}  // namespace c2g
