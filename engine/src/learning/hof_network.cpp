// The c2g-HOF network, its files, and the LearnedModel used on the query path (LibTorch TU 1 of 2).
#include <yaml-cpp/yaml.h>

#include <cmath>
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
  e << YAML::Key << "goal_head" << YAML::Value << s.arch.goal_head;
  e << YAML::Key << "goal_hidden" << YAML::Value << s.arch.goal_hidden;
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

using RowMatrix = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// The c2g MLP's layers from its flat parameter vector (per layer: out x in weights row-major, then out biases).
C2GFunction::Layers layers_from(const HofSpec& spec, const float* p) {
  C2GFunction::Layers layers;
  long in = spec.mlp_inputs();
  for (int l = 0; l <= spec.arch.layers; ++l) {
    const long out = l == spec.arch.layers ? 1 : spec.arch.hidden;
    C2GFunction::Layer layer;
    layer.w = Eigen::Map<const RowMatrix>(p, out, in);
    p += out * in;
    layer.b = Eigen::Map<const Eigen::VectorXf>(p, out);
    p += out;
    layers.push_back(std::move(layer));
    in = out;
  }
  return layers;
}

std::size_t layer_bytes(const C2GFunction::Layer& l) {
  return static_cast<std::size_t>(l.w.size() + l.b.size()) * sizeof(float);
}

class TorchEncoding : public WorkspaceEncoding {
 public:
  std::size_t memory_bytes() const override {
    std::size_t bytes = static_cast<std::size_t>(features.defined() ? features.numel() : 0) * sizeof(float);
    bytes += static_cast<std::size_t>(code.size()) * sizeof(float) + layer_bytes(first);
    if (rest)
      for (const auto& l : *rest) bytes += layer_bytes(l);
    return bytes;
  }
  torch::Tensor features;  // full head: the trunk's output, fed to the goal branch for every goal
  // first_layer head: the workspace code and the generated MLP; a goal only offsets the first layer.
  Eigen::VectorXf code;
  C2GFunction::Layer first;
  std::shared_ptr<const C2GFunction::Layers> rest;
};

// Where LibTorch runs on OpenBLAS, its pool spins in sched_yield between calls; the query path wants one thread.
extern "C" void openblas_set_num_threads(int) __attribute__((weak));

class TorchLearnedModel : public LearnedModel {
 public:
  TorchLearnedModel(HofNet net, std::string description) : net_(std::move(net)), description_(std::move(description)) {
    net_->eval();
    torch::set_num_threads(1);
    if (openblas_set_num_threads) openblas_set_num_threads(1);
    if (net_->spec().first_layer_head()) {
      for (const auto& p : net_->named_parameters()) {
        const torch::Tensor t = p.value().detach().contiguous();
        if (p.key() == "goal1.weight")
          goal1_w_ = Eigen::Map<const RowMatrix>(t.data_ptr<float>(), t.size(0), t.size(1));
        if (p.key() == "goal1.bias") goal1_b_ = Eigen::Map<const Eigen::VectorXf>(t.data_ptr<float>(), t.size(0));
        if (p.key() == "fc2_goal.weight")
          goal2_w_ = Eigen::Map<const RowMatrix>(t.data_ptr<float>(), t.size(0), t.size(1));
        if (p.key() == "fc2_goal.bias") goal2_b_ = Eigen::Map<const Eigen::VectorXf>(t.data_ptr<float>(), t.size(0));
      }
    }
  }

  std::shared_ptr<const WorkspaceEncoding> encode(const CMap& cmap) const override {
    torch::NoGradGuard ng;
    std::vector<int64_t> shape{1, 1};
    for (int c : cmap.n) shape.push_back(c);
    std::vector<float> cells(cmap.cells.begin(), cmap.cells.end());
    auto t = torch::from_blob(cells.data(), shape, torch::kFloat).clone();
    auto enc = std::make_shared<TorchEncoding>();
    const torch::Tensor features = net_->trunk_forward(t);
    if (!net_->spec().first_layer_head()) {
      enc->features = features;
      return enc;
    }
    auto [code, w] = net_->workspace_weights(features);
    code = code.contiguous();
    w = w.contiguous();
    enc->code = Eigen::Map<const Eigen::VectorXf>(code.data_ptr<float>(), code.size(1));
    auto layers = layers_from(net_->spec(), w.data_ptr<float>());
    enc->first = std::move(layers.front());
    layers.erase(layers.begin());
    enc->rest = std::make_shared<const C2GFunction::Layers>(std::move(layers));
    return enc;
  }

  std::shared_ptr<const C2GFunction> function(const WorkspaceEncoding& enc, const Config& goal) const override {
    return functions(enc, {goal}).front();
  }

  std::vector<std::shared_ptr<const C2GFunction>> functions(const WorkspaceEncoding& encoding,
                                                            const std::vector<Config>& goals) const override {
    const auto& spec = net_->spec();
    const auto& enc = dynamic_cast<const TorchEncoding&>(encoding);
    const int d = spec.dims(), n = static_cast<int>(goals.size());
    std::vector<std::shared_ptr<const C2GFunction>> out;
    if (n == 0) return out;
    if (spec.first_layer_head()) {
      // [code; goal_n] for every goal as the columns of one matrix: two small GEMMs in Eigen, no LibTorch.
      const long latent = enc.code.size();
      Eigen::MatrixXf in(latent + d, n);
      for (int k = 0; k < n; ++k) {
        in.col(k).head(latent) = enc.code;
        for (int j = 0; j < d; ++j) {
          const auto& l = spec.limits[static_cast<std::size_t>(j)];
          in(latent + j, k) =
              static_cast<float>(2 * (goals[static_cast<std::size_t>(k)][j] - l.min) / (l.max - l.min) - 1);
        }
      }
      const Eigen::MatrixXf hidden = ((goal1_w_ * in).colwise() + goal1_b_).cwiseMax(0.0f);
      const Eigen::MatrixXf offsets = (goal2_w_ * hidden).colwise() + goal2_b_;
      const long h = enc.first.w.rows(), inputs = enc.first.w.cols();
      for (int k = 0; k < n; ++k) {
        C2GFunction::Layer first = enc.first;
        first.w += Eigen::Map<const RowMatrix>(offsets.col(k).data(), h, inputs);
        first.b += offsets.col(k).segment(h * inputs, h);
        out.push_back(std::make_shared<C2GFunction>(std::move(first), enc.rest, spec.limits,
                                                    goals[static_cast<std::size_t>(k)], spec.value_scale));
      }
      return out;
    }
    torch::NoGradGuard ng;
    std::vector<float> g;
    for (const auto& goal : goals)
      for (int j = 0; j < d; ++j) g.push_back(static_cast<float>(goal[j]));
    auto gn = normalise(spec, torch::from_blob(g.data(), {n, d}, torch::kFloat).clone());
    std::vector<int64_t> shape(enc.features.sizes().begin(), enc.features.sizes().end());
    shape[0] = n;
    const torch::Tensor w = net_->weights(enc.features.expand(shape), gn).contiguous();
    for (int k = 0; k < n; ++k) {
      auto layers = layers_from(spec, w.data_ptr<float>() + static_cast<long>(k) * w.size(1));
      C2GFunction::Layer first = std::move(layers.front());
      layers.erase(layers.begin());
      out.push_back(std::make_shared<C2GFunction>(std::move(first),
                                                  std::make_shared<const C2GFunction::Layers>(std::move(layers)),
                                                  spec.limits, goals[static_cast<std::size_t>(k)], spec.value_scale));
    }
    return out;
  }

  std::string description() const override { return description_; }

 private:
  mutable HofNet net_;  // torch modules have no const forward; inference does not modify it
  std::string description_;
  RowMatrix goal1_w_, goal2_w_;  // first_layer head, copied out of LibTorch for the query path
  Eigen::VectorXf goal1_b_, goal2_b_;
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
  if (!y.IsMap() || !y["format"] || !y["format"].IsScalar() || y["format"].as<std::string>() != "c2g-hof-1")
    throw InputError(yaml_path + ": not a c2g-hof-1 model description");
  // Every key is read inside one try (a key of the wrong type names itself) and every size is bounded before
  // LibTorch allocates a network of it: a model file is outside input too.
  auto integer = [&](const char* key, int lo, int hi, const int* fallback) {
    const YAML::Node n = y[key];
    if (!n && fallback) return *fallback;
    int v = 0;
    bool ok = n && n.IsScalar();
    try {
      if (ok) v = n.as<int>();
    } catch (const YAML::Exception&) {
      ok = false;
    }
    if (!ok) throw InputError(yaml_path + ": key '" + key + "': missing or not an integer");
    if (v < lo || v > hi)
      throw InputError(yaml_path + ": key '" + key + "': " + std::to_string(v) + " is outside [" + std::to_string(lo) +
                       ", " + std::to_string(hi) + "]");
    return v;
  };
  HofArchitecture arch;
  arch.hidden = integer("hidden", 1, C2GFunction::kMaxWidth, nullptr);
  arch.layers = integer("layers", 1, C2GFunction::kMaxLayers - 1, nullptr);
  arch.trunk = integer("trunk", 2, 1024, nullptr);
  arch.branch = integer("branch", 1, 1024, nullptr);
  arch.latent = integer("latent", 1, 4096, nullptr);
  arch.goal_hidden = integer("goal_hidden", 1, 4096, &arch.goal_hidden);
  std::string kind;
  std::vector<int> cells;
  std::vector<std::vector<double>> limits;
  try {
    arch.goal_head = y["goal_head"].as<std::string>("full");  // models before the first_layer head
    kind = y["robot_kind"].as<std::string>("");
    if (y["cells"]) cells = y["cells"].as<std::vector<int>>();
    if (y["limits"]) limits = y["limits"].as<std::vector<std::vector<double>>>();
  } catch (const YAML::Exception& e) {
    throw InputError(yaml_path + ": key goal_head, robot_kind, cells or limits has the wrong type: " + e.what());
  }
  HofSpec spec = make_hof_spec(robot, arch);
  if (arch.goal_head != "full" && arch.goal_head != "first_layer")
    throw InputError(yaml_path + ": unknown goal_head '" + arch.goal_head + "' (known: full, first_layer)");
  if (kind != robot.kind())
    throw InputError(dir + ": the model is for a '" + kind + "' robot, not '" + robot.kind() + "'");
  if (cells != robot.cmap_cells())
    throw InputError(dir + ": the model was trained on a C-map of other cell counts than the robot file's cmap.cells");
  for (std::size_t j = 0; j < spec.limits.size(); ++j) {
    const auto l = limits.size() == spec.limits.size() ? limits[j] : std::vector<double>{};
    if (l.size() != 2 || std::abs(l[0] - spec.limits[j].min) > 1e-6 || std::abs(l[1] - spec.limits[j].max) > 1e-6)
      throw InputError(dir + ": the model's joint limits differ from the robot file's (joint " + std::to_string(j) +
                       ")");
  }
  try {
    spec.value_scale = y["value_scale"].as<float>(spec.value_scale);
  } catch (const YAML::Exception&) {
    throw InputError(yaml_path + ": key 'value_scale': not a number");
  }
  if (!std::isfinite(spec.value_scale) || !(spec.value_scale > 0))
    throw InputError(yaml_path + ": key 'value_scale': must be a positive finite number");
  // The weight generator (latent x MLP parameters) dominates; 64 M parameters is 256 MB, 7x the shipped arm3 model.
  constexpr double kMaxParameters = 64e6;
  const double generator = static_cast<double>(arch.latent) * static_cast<double>(spec.mlp_params());
  if (generator > kMaxParameters)
    throw InputError(yaml_path + ": keys hidden, layers and latent make a weight generator of " +
                     std::to_string(static_cast<long>(generator)) + " parameters, above the limit of 64,000,000");
  HofNet net(nullptr);
  try {
    net = HofNet(spec);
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
  return std::make_shared<TorchLearnedModel>(net, dir + " (" + kind + ", hidden " + std::to_string(arch.hidden) + "x" +
                                                      std::to_string(arch.layers) + ", " + arch.goal_head +
                                                      " goal head)");
}

}  // namespace c2g
