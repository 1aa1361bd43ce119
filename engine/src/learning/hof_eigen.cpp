// The c2g-HOF network evaluated in Eigen (no LibTorch on the query path): LearnedModel::load reads a model
// directory's model.yaml and weights.safetensors and builds the layers of hof_spec.hpp; the encoder checks the
// caller's deadline between layers. Equal to the LibTorch network of training/ (tests/engine/test_eigen_encoder.cpp).
#include <cmath>
#include <filesystem>

#include "c2g/common/safetensors.hpp"
#include "c2g/common/status.hpp"
#include "c2g/learning/hof_spec.hpp"
#include "c2g/learning/learned_model.hpp"
#include "c2g/planning/planner.hpp"
#include "conv_layer.hpp"
#include "kernels.hpp"

namespace c2g {

namespace {

using RowMatrix = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

using View = MappedTensors::View;

const View& tensor(const MappedTensors& t, const std::string& file, const std::string& name,
                   const std::vector<int64_t>& shape) {
  const View* v = t.find(name);
  if (!v) throw InputError(file + ": missing tensor '" + name + "'");
  if (v->shape != shape) throw InputError(file + ": tensor '" + name + "' has the wrong shape for model.yaml");
  return *v;
}

struct Dense {
  RowMatrix w;  // out x in
  Eigen::VectorXf b;
};

Dense dense(const MappedTensors& t, const std::string& file, const std::string& name, long out, long in) {
  const auto& w = tensor(t, file, name + ".weight", {out, in});
  const auto& b = tensor(t, file, name + ".bias", {out});
  return {Eigen::Map<const RowMatrix>(w.data, out, in), Eigen::Map<const Eigen::VectorXf>(b.data, out)};
}

// A dense layer kept column-major, for matmul() (the AVX2 kernels where the CPU has them).
struct ColumnDense {
  Eigen::MatrixXf w;  // out x in
  Eigen::VectorXf b;
};

ColumnDense column_dense(const MappedTensors& t, const std::string& file, const std::string& name, long out, long in) {
  Dense d = dense(t, file, name, out, in);
  return {d.w, std::move(d.b)};
}

// The c2g MLP's layers from its flat parameter vector (per layer: out x in weights row-major, then out biases).
C2GFunction::Layers layers_from(const HofSpec& spec, const float* p) {
  C2GFunction::Layers layers;
  long in = spec.mlp_inputs();
  for (int l = 0; l <= spec.arch.layers; ++l) {
    const long out = l == spec.arch.layers ? 1 : spec.arch.hidden;
    C2GFunction::Layer layer;
    layer.w = Eigen::Map<const RowMatrix>(p, out, in);
    if (l > 0) layer.wc = layer.w;
    p += out * in;
    layer.b = Eigen::Map<const Eigen::VectorXf>(p, out);
    p += out;
    layers.push_back(std::move(layer));
    in = out;
  }
  return layers;
}

std::size_t layer_bytes(const C2GFunction::Layer& l) {
  return static_cast<std::size_t>(l.w.size() + l.b.size() + l.wc.size()) * sizeof(float);
}

class EigenEncoding : public WorkspaceEncoding {
 public:
  std::size_t memory_bytes() const override {
    std::size_t bytes = static_cast<std::size_t>(features.size() + code.size()) * sizeof(float) + layer_bytes(first);
    if (rest)
      for (const auto& l : *rest) bytes += layer_bytes(l);
    return bytes;
  }
  Eigen::MatrixXf features;  // full head: the trunk's output (channels x positions), fed to the branch per goal
  // first_layer head: the workspace code and the generated MLP; a goal only offsets the first layer.
  Eigen::VectorXf code;
  C2GFunction::Layer first;
  std::shared_ptr<const C2GFunction::Layers> rest;
};

class EigenLearnedModel : public LearnedModel {
 public:
  EigenLearnedModel(HofSpec spec, const MappedTensors& t, const std::string& file, std::string description)
      : spec_(std::move(spec)), description_(std::move(description)) {
    const int d = spec_.dims();
    const auto& a = spec_.arch;
    const bool full = !spec_.first_layer_head();
    auto conv = [&](const std::string& name, int in, int out, int stride) {
      std::vector<int64_t> shape{out, in};
      shape.insert(shape.end(), static_cast<std::size_t>(d), 3);
      return ConvLayer(d, stride, tensor(t, file, name + ".weight", shape), tensor(t, file, name + ".bias", {out}),
                       name);
    };
    trunk_ = {conv("trunk.0", 1, a.trunk / 2, 1), conv("trunk.2", a.trunk / 2, a.trunk, 2),
              conv("trunk.4", a.trunk, a.trunk, 2)};
    branch_ = {conv("branch.0", a.trunk + (full ? 1 : 0), a.branch, 1), conv("branch.2", a.branch, a.branch, 2),
               conv("branch.4", a.branch, a.branch, 2)};
    for (int j = 0; j < d; ++j) grid_.n[static_cast<std::size_t>(j)] = spec_.cells[static_cast<std::size_t>(j)];
    trunk_grid_ = grid_;
    for (const auto& l : trunk_) trunk_grid_ = l.output_grid(trunk_grid_);
    branch_grid_ = trunk_grid_;
    for (const auto& l : branch_) branch_grid_ = l.output_grid(branch_grid_);
    const long positions = branch_grid_.positions(), flat = a.branch * positions;
    fc1_ = dense(t, file, "fc1", a.latent, flat + (full ? d : 0));
    // PyTorch flattens channel-major (c * positions + p); the branch output here is position-major (p * C + c).
    const RowMatrix torch_order = fc1_.w;
    for (long c = 0; c < a.branch; ++c)
      for (long p = 0; p < positions; ++p) fc1_.w.col(p * a.branch + c) = torch_order.col(c * positions + p);
    // Column-major, as generate() reads whole columns: PyTorch's row-major [parameters, latent] transposed once at
    // load, 16 rows at a time so that the reads stay in cache.
    const long params = spec_.mlp_params();
    const float* w2 = tensor(t, file, "fc2.weight", {params, a.latent}).data;
    fc2_w_.resize(params, a.latent);
    constexpr long kTile = 16;
    float* dst = fc2_w_.data();
    for (long r0 = 0; r0 < params; r0 += kTile) {
      const long r1 = std::min(r0 + kTile, params);
      for (long c = 0; c < a.latent; ++c)
        for (long r = r0; r < r1; ++r) dst[c * params + r] = w2[r * a.latent + c];
    }
    fc2_b_ = Eigen::Map<const Eigen::VectorXf>(tensor(t, file, "fc2.bias", {params}).data, params);
    const auto& base = tensor(t, file, "base", {spec_.mlp_params()});
    base_ = Eigen::Map<const Eigen::VectorXf>(base.data, spec_.mlp_params());
    if (!full) {
      goal1_ = column_dense(t, file, "goal1", a.goal_hidden, a.latent + d);
      goal2_ = column_dense(t, file, "fc2_goal", spec_.first_layer_params(), a.goal_hidden);
    }
    // Cell-centre coordinates of the trunk's output in [-1, 1], for the full head's goal-distance channel.
    coords_.resize(d, trunk_grid_.positions());
    for (int p = 0; p < trunk_grid_.positions(); ++p) {
      int rest = p;
      for (int j = 2; j >= 0; --j) {
        const int n = trunk_grid_.n[static_cast<std::size_t>(j)], i = rest % n;
        rest /= n;
        if (j < d) coords_(j, p) = static_cast<float>((2.0 * i + 1) / n - 1);
      }
    }
  }

  std::shared_ptr<const WorkspaceEncoding> encode(const CMap& cmap, const Termination& stop) const override {
    if (cmap.n != spec_.cells) throw InputError("the C-map's cell counts differ from the model's");
    Scratch& s = scratch();
    float* x = grow(&s.a, cmap.cells.size());
    for (std::size_t p = 0; p < cmap.cells.size(); ++p) x[p] = cmap.cells[p];
    const float* features = run(trunk_, grid_, x, &s.a, &s.b, &s.cols, stop);
    if (!features) return nullptr;
    auto enc = std::make_shared<EigenEncoding>();
    if (!spec_.first_layer_head()) {
      enc->features = Eigen::Map<const Eigen::MatrixXf>(features, spec_.arch.trunk, trunk_grid_.positions());
      return enc;
    }
    Eigen::VectorXf code;
    if (!branch_code(features, Eigen::VectorXf(), stop, &code)) return nullptr;
    Eigen::VectorXf w;
    if (!generate(code, stop, &w)) return nullptr;
    enc->code = std::move(code);
    auto layers = layers_from(spec_, w.data());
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
    const auto& enc = dynamic_cast<const EigenEncoding&>(encoding);
    const int d = spec_.dims(), n = static_cast<int>(goals.size());
    std::vector<std::shared_ptr<const C2GFunction>> out;
    if (n == 0) return out;
    Eigen::MatrixXf gn(d, n);
    for (int k = 0; k < n; ++k)
      for (int j = 0; j < d; ++j) {
        const auto& l = spec_.limits[static_cast<std::size_t>(j)];
        gn(j, k) = static_cast<float>(2 * (goals[static_cast<std::size_t>(k)][j] - l.min) / (l.max - l.min) - 1);
      }
    if (spec_.first_layer_head()) {
      // [code; goal_n] for every goal as the columns of one matrix: two small GEMMs (a new goal's whole cost).
      const long latent = enc.code.size(), gh = goal1_.w.rows(), params = goal2_.w.rows();
      Eigen::MatrixXf in(latent + d, n), hidden(gh, n), offsets(params, n);
      in.topRows(latent) = enc.code.replicate(1, n);
      in.bottomRows(d) = gn;
      matmul(goal1_.w.data(), in.data(), hidden.data(), gh, latent + d, n);
      hidden = (hidden.colwise() + goal1_.b).cwiseMax(0.0f);
      matmul(goal2_.w.data(), hidden.data(), offsets.data(), params, gh, n);
      offsets.colwise() += goal2_.b;
      const long h = enc.first.w.rows(), inputs = enc.first.w.cols();
      for (int k = 0; k < n; ++k) {
        C2GFunction::Layer first = enc.first;
        first.w += Eigen::Map<const RowMatrix>(offsets.col(k).data(), h, inputs);
        first.b += offsets.col(k).segment(h * inputs, h);
        out.push_back(std::make_shared<C2GFunction>(std::move(first), enc.rest, spec_.limits,
                                                    goals[static_cast<std::size_t>(k)], spec_.value_scale));
      }
      return out;
    }
    // Full head: the branch sees the trunk's features and the goal-distance channel, once per goal.
    const Termination never;
    Eigen::MatrixXf x(enc.features.rows() + 1, enc.features.cols());
    x.topRows(enc.features.rows()) = enc.features;
    for (int k = 0; k < n; ++k) {
      x.bottomRows(1) = ((coords_.colwise() - gn.col(k)).colwise().norm() / std::sqrt(4.0f * d));
      Eigen::VectorXf code, w;
      branch_code(x.data(), gn.col(k), never, &code);
      generate(code, never, &w);
      auto layers = layers_from(spec_, w.data());
      C2GFunction::Layer first = std::move(layers.front());
      layers.erase(layers.begin());
      out.push_back(std::make_shared<C2GFunction>(std::move(first),
                                                  std::make_shared<const C2GFunction::Layers>(std::move(layers)),
                                                  spec_.limits, goals[static_cast<std::size_t>(k)], spec_.value_scale));
    }
    return out;
  }

  std::string description() const override { return description_; }

 private:
  // Per-thread buffers of the encoder (reused between calls: a fresh multi-megabyte allocation per layer costs page
  // faults that were measured at a tenth of the encoding). About 10 MB per planning thread for arm3.
  struct Scratch {
    std::vector<float> a, b, c, d, cols;
  };
  static Scratch& scratch() {
    thread_local Scratch s;
    return s;
  }
  static float* grow(std::vector<float>* v, std::size_t n) {
    if (v->size() < n) v->resize(n);
    return v->data();
  }
  // Runs conv layers from grid g, x in *one (or anywhere), ping-ponging between *one and *two; the output, or
  // nullptr when stopped.
  static const float* run(const std::vector<ConvLayer>& layers, ConvGrid g, const float* x, std::vector<float>* one,
                          std::vector<float>* two, std::vector<float>* cols, const Termination& stop) {
    for (const auto& l : layers) {
      if (stop()) return nullptr;
      const ConvGrid og = l.output_grid(g);
      std::vector<float>* out = x == one->data() ? two : one;
      float* y = grow(out, static_cast<std::size_t>(l.out_channels()) * og.positions());
      l.forward(x, g, y, cols);
      x = y;
      g = og;
    }
    return x;
  }
  // branch -> flatten (+ goal) -> fc1 -> ReLU, from the branch's input (channels x trunk positions); false when
  // stopped.
  bool branch_code(const float* x, const Eigen::VectorXf& goal_n, const Termination& stop,
                   Eigen::VectorXf* code) const {
    Scratch& s = scratch();
    const float* out = run(branch_, trunk_grid_, x, &s.c, &s.d, &s.cols, stop);
    if (!out) return false;
    const long flat = static_cast<long>(spec_.arch.branch) * branch_grid_.positions();
    Eigen::VectorXf in(flat + goal_n.size());
    in.head(flat) = Eigen::Map<const Eigen::VectorXf>(out, flat);
    in.tail(goal_n.size()) = goal_n;
    *code = ((fc1_.w * in) + fc1_.b).cwiseMax(0.0f);
    return true;
  }

  // The c2g MLP's parameters from a workspace code: base + b + W code. W is the largest matrix (MLP parameters x
  // latent, 35 MB for arm3) and the code is mostly zeros after its ReLU (225 of 256 for arm3 on a training C-map), so
  // only the columns of its non-zero entries are read; the deadline is checked between them. False when stopped.
  bool generate(const Eigen::VectorXf& code, const Termination& stop, Eigen::VectorXf* w) const {
    *w = base_ + fc2_b_;
    for (long l = 0; l < code.size(); ++l) {
      if (code[l] == 0.0f) continue;
      if (stop()) return false;
      w->noalias() += code[l] * fc2_w_.col(l);
    }
    return true;
  }

  HofSpec spec_;
  std::string description_;
  std::vector<ConvLayer> trunk_, branch_;
  ConvGrid grid_, trunk_grid_, branch_grid_;
  Dense fc1_;
  ColumnDense goal1_, goal2_;
  Eigen::MatrixXf fc2_w_;
  Eigen::VectorXf fc2_b_;
  Eigen::VectorXf base_;
  Eigen::MatrixXf coords_;  // d x trunk positions
};

}  // namespace

std::shared_ptr<const WorkspaceEncoding> LearnedModel::encode(const CMap& cmap) const {
  return encode(cmap, Termination());
}

std::shared_ptr<LearnedModel> LearnedModel::load(const std::string& dir, const RobotModel& robot) {
  HofSpec spec = read_hof_spec(dir, robot);
  const std::string file = dir + "/" + kHofWeightsFile;
  if (!std::filesystem::exists(file)) {
    const bool old = std::filesystem::exists(dir + "/weights.pt");
    throw InputError(
        "model directory " + dir + " has no " + kHofWeightsFile +
        (old ? " (it has a LibTorch weights.pt of an older c2g: convert it with c2g-train --convert-pt)" : ""));
  }
  const MappedTensors t(file);
  const std::string kind = spec.any_arm() ? "any " + std::to_string(spec.dims()) + "-joint arm" : spec.robot_kind;
  const std::string description = dir + " (" + kind + ", hidden " + std::to_string(spec.arch.hidden) + "x" +
                                  std::to_string(spec.arch.layers) + ", " + spec.arch.goal_head + " goal head, Eigen " +
                                  kernel_build() + ")";
  return std::make_shared<EigenLearnedModel>(std::move(spec), t, file, description);
}

}  // namespace c2g
