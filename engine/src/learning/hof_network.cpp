// The c2g-HOF network, its files, and the LearnedModel used on the query path (LibTorch TU 1 of 2).
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "c2g/common/status.hpp"
#include "c2g/learning/learned_model.hpp"
#include "hof_torch.hpp"

namespace c2g {

long HofSpec::mlp_params() const {
  const long h = arch.hidden, in = mlp_inputs();
  return (in * h + h) + (arch.layers - 1) * (h * h + h) + (h + 1);
}

HofSpec make_hof_spec(const RobotModel& robot, const HofArchitecture& arch) {
  HofSpec s;
  s.robot_kind = robot.kind();
  s.cells = robot.cmap_cells();
  s.limits = robot.limits();
  s.arch = arch;
  // One normalised unit is half a joint range: for +-pi joints, pi radians.
  double span = 0;
  for (const auto& l : s.limits) span += (l.max - l.min) / 2;
  s.value_scale = static_cast<float>(span / s.dims());
  return s;
}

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
  branch_->push_back(conv(d, a.trunk + 1, a.branch, 1));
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
  fc1_ = register_module("fc1", torch::nn::Linear(flat + d, a.latent));
  fc2_ = register_module("fc2", torch::nn::Linear(a.latent, spec.mlp_params()));
  {
    torch::NoGradGuard ng;
    fc2_->weight.mul_(0.05);  // start close to the shared base function
    fc2_->bias.zero_();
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

torch::Tensor HofNetImpl::weights(const torch::Tensor& features, const torch::Tensor& goals_n) {
  const int64_t b = features.size(0);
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

std::string spec_yaml(const HofSpec& s) {
  YAML::Emitter e;
  e << YAML::BeginMap;
  e << YAML::Key << "format" << YAML::Value << "c2g-hof-1";
  e << YAML::Key << "robot_kind" << YAML::Value << s.robot_kind;
  e << YAML::Key << "cells" << YAML::Value << YAML::Flow << s.cells;
  e << YAML::Key << "limits" << YAML::Value << YAML::BeginSeq;
  for (const auto& l : s.limits) e << YAML::Flow << std::vector<double>{l.min, l.max};
  e << YAML::EndSeq;
  e << YAML::Key << "value_scale" << YAML::Value << s.value_scale;
  e << YAML::Key << "hidden" << YAML::Value << s.arch.hidden;
  e << YAML::Key << "layers" << YAML::Value << s.arch.layers;
  e << YAML::Key << "trunk" << YAML::Value << s.arch.trunk;
  e << YAML::Key << "branch" << YAML::Value << s.arch.branch;
  e << YAML::Key << "latent" << YAML::Value << s.arch.latent;
  e << YAML::EndMap;
  return e.c_str();
}

}  // namespace

void save_hof(const HofNet& net, const std::string& dir, const std::string& extra_yaml) {
  std::filesystem::create_directories(dir);
  torch::serialize::OutputArchive archive;
  for (const auto& p : net->named_parameters()) archive.write(p.key(), p.value().detach().to(torch::kCPU));
  const std::string tmp = dir + "/weights.pt.tmp";
  archive.save_to(tmp);
  std::filesystem::rename(tmp, dir + "/weights.pt");
  std::ofstream yaml(dir + "/model.yaml");
  yaml << spec_yaml(net->spec()) << "\n" << extra_yaml;
}

namespace {

class TorchEncoding : public WorkspaceEncoding {
 public:
  explicit TorchEncoding(torch::Tensor f) : features(std::move(f)) {}
  std::size_t memory_bytes() const override { return static_cast<std::size_t>(features.numel()) * sizeof(float); }
  torch::Tensor features;
};

class TorchLearnedModel : public LearnedModel {
 public:
  TorchLearnedModel(HofNet net, std::string description) : net_(std::move(net)), description_(std::move(description)) {
    net_->eval();
  }

  std::shared_ptr<const WorkspaceEncoding> encode(const CMap& cmap) const override {
    torch::NoGradGuard ng;
    std::vector<int64_t> shape{1, 1};
    for (int c : cmap.n) shape.push_back(c);
    std::vector<float> cells(cmap.cells.begin(), cmap.cells.end());
    auto t = torch::from_blob(cells.data(), shape, torch::kFloat).clone();
    return std::make_shared<TorchEncoding>(net_->trunk_forward(t));
  }

  std::shared_ptr<const C2GFunction> function(const WorkspaceEncoding& enc, const Config& goal) const override {
    torch::NoGradGuard ng;
    const auto& spec = net_->spec();
    std::vector<float> g(goal.data(), goal.data() + goal.size());
    auto gn = normalise(spec, torch::from_blob(g.data(), {1, spec.dims()}, torch::kFloat).clone());
    const auto& features = dynamic_cast<const TorchEncoding&>(enc).features;
    const torch::Tensor w = net_->weights(features, gn).contiguous();
    const float* p = w.data_ptr<float>();
    std::vector<C2GFunction::Layer> layers;
    long in = spec.mlp_inputs();
    for (int l = 0; l <= spec.arch.layers; ++l) {
      const long out = l == spec.arch.layers ? 1 : spec.arch.hidden;
      C2GFunction::Layer layer;
      layer.w = Eigen::Map<const Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(p, out, in);
      p += out * in;
      layer.b = Eigen::Map<const Eigen::VectorXf>(p, out);
      p += out;
      layers.push_back(std::move(layer));
      in = out;
    }
    return std::make_shared<C2GFunction>(std::move(layers), spec.limits, goal, spec.value_scale);
  }

  std::string description() const override { return description_; }

 private:
  mutable HofNet net_;  // torch modules have no const forward; inference does not modify it
  std::string description_;
};

}  // namespace

std::shared_ptr<LearnedModel> LearnedModel::load(const std::string& dir, const RobotModel& robot) {
  const std::string yaml_path = dir + "/model.yaml", weights_path = dir + "/weights.pt";
  if (!std::filesystem::exists(yaml_path)) throw InputError("model directory " + dir + " has no model.yaml");
  if (!std::filesystem::exists(weights_path)) throw InputError("model directory " + dir + " has no weights.pt");
  YAML::Node y;
  try {
    y = YAML::LoadFile(yaml_path);
  } catch (const YAML::Exception& e) {
    throw InputError(yaml_path + ": not valid YAML: " + e.what());
  }
  if (!y.IsMap() || y["format"].as<std::string>("") != "c2g-hof-1")
    throw InputError(yaml_path + ": not a c2g-hof-1 model description");
  HofArchitecture arch;
  try {
    arch.hidden = y["hidden"].as<int>();
    arch.layers = y["layers"].as<int>();
    arch.trunk = y["trunk"].as<int>();
    arch.branch = y["branch"].as<int>();
    arch.latent = y["latent"].as<int>();
  } catch (const YAML::Exception& e) {
    throw InputError(yaml_path + ": missing or bad architecture key: " + e.what());
  }
  HofSpec spec = make_hof_spec(robot, arch);
  const std::string kind = y["robot_kind"].as<std::string>("");
  if (kind != robot.kind())
    throw InputError(dir + ": the model is for a '" + kind + "' robot, not '" + robot.kind() + "'");
  if (y["cells"].as<std::vector<int>>(std::vector<int>{}) != robot.cmap_cells())
    throw InputError(dir + ": the model was trained on a C-map of other cell counts than the robot file's cmap.cells");
  const auto limits = y["limits"];
  for (std::size_t j = 0; j < spec.limits.size(); ++j) {
    const auto l = limits && limits.IsSequence() && limits.size() == spec.limits.size()
                       ? limits[j].as<std::vector<double>>()
                       : std::vector<double>{};
    if (l.size() != 2 || std::abs(l[0] - spec.limits[j].min) > 1e-6 || std::abs(l[1] - spec.limits[j].max) > 1e-6)
      throw InputError(dir + ": the model's joint limits differ from the robot file's (joint " + std::to_string(j) +
                       ")");
  }
  spec.value_scale = y["value_scale"].as<float>(spec.value_scale);
  HofNet net(spec);
  try {
    torch::serialize::InputArchive archive;
    archive.load_from(weights_path);
    torch::NoGradGuard ng;
    for (auto& p : net->named_parameters()) {
      torch::Tensor t;
      if (!archive.try_read(p.key(), t)) throw InputError(weights_path + ": missing tensor '" + p.key() + "'");
      if (t.sizes() != p.value().sizes())
        throw InputError(weights_path + ": tensor '" + p.key() + "' has the wrong shape for model.yaml");
      p.value().copy_(t);
    }
  } catch (const c10::Error& e) {
    throw InputError(weights_path + ": corrupt or unreadable weights: " + std::string(e.what_without_backtrace()));
  }
  return std::make_shared<TorchLearnedModel>(
      net, dir + " (" + kind + ", hidden " + std::to_string(arch.hidden) + "x" + std::to_string(arch.layers) + ")");
}

}  // namespace c2g
