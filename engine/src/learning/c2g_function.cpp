// Eigen evaluator of the generated cost-to-go MLP, with analytic back-propagation for the gradient.
#include "c2g/common/status.hpp"
#include "c2g/learning/learned_model.hpp"

namespace c2g {

C2GFunction::C2GFunction(std::vector<Layer> layers, std::vector<JointLimit> limits, Config goal, float value_scale)
    : layers_(std::move(layers)), limits_(std::move(limits)), goal_(std::move(goal)), value_scale_(value_scale) {
  const int d = static_cast<int>(limits_.size());
  if (layers_.empty() || layers_.front().w.cols() != 2 * d || layers_.back().w.rows() != 1)
    throw InputError("c2g MLP shape does not match a robot with " + std::to_string(d) + " joints");
}

Eigen::VectorXf C2GFunction::features(const Config& q) const {
  const int d = static_cast<int>(limits_.size());
  Eigen::VectorXf x(2 * d);
  for (int j = 0; j < d; ++j) {
    const double span = limits_[j].max - limits_[j].min;
    const double qn = 2 * (q[j] - limits_[j].min) / span - 1, gn = 2 * (goal_[j] - limits_[j].min) / span - 1;
    x[j] = static_cast<float>(qn);
    x[d + j] = static_cast<float>(qn - gn);
  }
  return x;
}

double C2GFunction::value(const Config& q) const {
  Eigen::VectorXf h = features(q);
  for (std::size_t i = 0; i + 1 < layers_.size(); ++i) h = (layers_[i].w * h + layers_[i].b).cwiseMax(0.0f);
  return static_cast<double>((layers_.back().w * h + layers_.back().b)[0]) * value_scale_;
}

double C2GFunction::value_and_gradient(const Config& q, Eigen::VectorXd* grad) const {
  const int d = static_cast<int>(limits_.size());
  std::vector<Eigen::VectorXf> pre;  // pre-activations of the hidden layers
  Eigen::VectorXf h = features(q);
  for (std::size_t i = 0; i + 1 < layers_.size(); ++i) {
    pre.push_back(layers_[i].w * h + layers_[i].b);
    h = pre.back().cwiseMax(0.0f);
  }
  const float out = (layers_.back().w * h + layers_.back().b)[0];
  Eigen::VectorXf g = layers_.back().w.row(0).transpose();
  for (int i = static_cast<int>(pre.size()) - 1; i >= 0; --i) {
    g = g.cwiseProduct((pre[static_cast<std::size_t>(i)].array() > 0.0f).cast<float>().matrix());
    g = layers_[static_cast<std::size_t>(i)].w.transpose() * g;
  }
  grad->resize(d);
  for (int j = 0; j < d; ++j) {
    const double span = limits_[j].max - limits_[j].min;
    (*grad)[j] = static_cast<double>(g[j] + g[d + j]) * 2.0 / span * value_scale_;
  }
  return static_cast<double>(out) * value_scale_;
}

Eigen::VectorXf C2GFunction::values(const Eigen::MatrixXd& qs) const {
  Eigen::MatrixXf h(2 * static_cast<int>(limits_.size()), qs.cols());
  for (int c = 0; c < qs.cols(); ++c) h.col(c) = features(qs.col(c));
  for (std::size_t i = 0; i + 1 < layers_.size(); ++i) h = ((layers_[i].w * h).colwise() + layers_[i].b).cwiseMax(0.0f);
  Eigen::MatrixXf out = (layers_.back().w * h).array() + layers_.back().b[0];
  return out.row(0).transpose() * value_scale_;
}

}  // namespace c2g
