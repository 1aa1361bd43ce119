#pragma once
// A trained c2g-HOF model (models/<name>/, hof_spec.hpp): the C-map encoder (run once per workspace and cached),
// the goal head that generates the c2g MLP weights, and the evaluator of that MLP. All of it runs in Eigen on the
// calling thread; LibTorch is only in training (training/).
#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "c2g/cmap/cmap.hpp"
#include "c2g/common/types.hpp"

namespace c2g {

class Termination;  // planning/planner.hpp

// The generated cost-to-go function f(q) for one workspace and goal: an MLP with ReLU hidden layers.
// Input features are (q_n, q_n - g_n) with q_n the configuration normalised to [-1, 1] over the joint limits.
// The input layer belongs to the goal; the deeper layers may be shared by every goal of a workspace. Evaluation
// works in fixed-size stack buffers (no allocation per call) in float32.
class C2GFunction {
 public:
  struct Layer {
    Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> w;  // out x in
    Eigen::VectorXf b;
    // w column-major, for the layers after the first: the evaluator skips the columns of the ReLU's zero outputs.
    Eigen::MatrixXf wc;
  };
  using Layers = std::vector<Layer>;
  static constexpr int kMaxWidth = 256;  // widest hidden layer the stack buffers hold
  static constexpr int kMaxLayers = 8;
  static constexpr int kMaxInputs = 16;  // planned joints

  C2GFunction(Layer first, std::shared_ptr<const Layers> rest, std::vector<JointLimit> limits, Config goal,
              float value_scale);
  // Cost-to-go estimate in radians.
  double value(const Config& q) const;
  // Value and analytic gradient with respect to q (radians).
  double value_and_gradient(const Config& q, Eigen::VectorXd* grad) const;
  const Config& goal() const { return goal_; }
  // Bytes this goal adds beyond the shared layers.
  std::size_t own_bytes() const;

 private:
  template <bool kGradient>
  double evaluate(const Config& q, Eigen::VectorXd* grad) const;
  Layer first_;
  std::shared_ptr<const Layers> rest_;
  std::vector<JointLimit> limits_;
  Config goal_;
  Eigen::VectorXf goal_n_;  // goal normalised to [-1, 1]
  float value_scale_;
};

// Goal-independent part of one workspace's encoding (cached per workspace).
class WorkspaceEncoding {
 public:
  virtual ~WorkspaceEncoding() = default;
  virtual std::size_t memory_bytes() const = 0;
};

class LearnedModel {
 public:
  virtual ~LearnedModel() = default;
  // Loads a model directory (model.yaml + weights.safetensors); throws InputError on a missing, corrupt or
  // mismatched model.
  static std::shared_ptr<LearnedModel> load(const std::string& dir, const RobotModel& robot);
  // The workspace's encoding; nullptr when `stop` fired first (it is checked between layers).
  virtual std::shared_ptr<const WorkspaceEncoding> encode(const CMap& cmap, const Termination& stop) const = 0;
  std::shared_ptr<const WorkspaceEncoding> encode(const CMap& cmap) const;  // never stops
  virtual std::shared_ptr<const C2GFunction> function(const WorkspaceEncoding& enc, const Config& goal) const = 0;
  // The functions of several goals at once (one matrix product instead of one per goal); equal to function().
  virtual std::vector<std::shared_ptr<const C2GFunction>> functions(const WorkspaceEncoding& enc,
                                                                    const std::vector<Config>& goals) const = 0;
  virtual std::string description() const = 0;
};

}  // namespace c2g
