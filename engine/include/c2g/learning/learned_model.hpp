#pragma once
// A trained c2g-HOF model (models/<robot>/): the C-map encoder (LibTorch, run once per workspace and cached),
// the goal head that generates the c2g MLP weights, and the Eigen evaluator of that MLP used on the query path.
#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "c2g/cmap/cmap.hpp"
#include "c2g/common/types.hpp"

namespace c2g {

// The generated cost-to-go function f(q) for one workspace and goal: an MLP with ReLU hidden layers.
// Input features are (q_n, q_n - g_n) with q_n the configuration normalised to [-1, 1] over the joint limits.
class C2GFunction {
 public:
  struct Layer {
    Eigen::MatrixXf w;  // out x in
    Eigen::VectorXf b;
  };
  C2GFunction(std::vector<Layer> layers, std::vector<JointLimit> limits, Config goal, float value_scale);
  // Cost-to-go estimate in radians.
  double value(const Config& q) const;
  // Value and analytic gradient with respect to q (radians).
  double value_and_gradient(const Config& q, Eigen::VectorXd* grad) const;
  // Batched values for many configurations (columns of qs).
  Eigen::VectorXf values(const Eigen::MatrixXd& qs) const;
  const Config& goal() const { return goal_; }
  const std::vector<Layer>& layers() const { return layers_; }
  Eigen::VectorXf features(const Config& q) const;

 private:
  std::vector<Layer> layers_;
  std::vector<JointLimit> limits_;
  Config goal_;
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
  // Loads models/<robot>/ (weights + model.yaml); throws InputError on a missing, corrupt or mismatched model.
  static std::shared_ptr<LearnedModel> load(const std::string& dir, const RobotModel& robot);
  virtual std::shared_ptr<const WorkspaceEncoding> encode(const CMap& cmap) const = 0;
  virtual std::shared_ptr<const C2GFunction> function(const WorkspaceEncoding& enc, const Config& goal) const = 0;
  virtual std::string description() const = 0;
};

}  // namespace c2g
