// Evaluator of the generated cost-to-go MLP, with analytic back-propagation for the gradient (kernels.hpp: the AVX2
// build where the CPU has it). One call costs a microsecond or two: the activations live in stack buffers, so the
// query path never allocates here.
#include "c2g/common/status.hpp"
#include "c2g/learning/learned_model.hpp"
#include "kernels.hpp"

namespace c2g {

static_assert(C2GFunction::kMaxWidth == kMlpMaxWidth && C2GFunction::kMaxLayers == kMlpMaxLayers,
              "the evaluator's limits are the kernel's");

C2GFunction::C2GFunction(Layer first, std::shared_ptr<const Layers> rest, std::vector<JointLimit> limits, Config goal,
                         float value_scale)
    : first_(std::move(first)),
      rest_(std::move(rest)),
      limits_(std::move(limits)),
      goal_(std::move(goal)),
      value_scale_(value_scale) {
  const int d = static_cast<int>(limits_.size());
  if (!rest_ || rest_->empty() || first_.w.cols() != 2 * d || rest_->back().w.rows() != 1)
    throw InputError("c2g MLP shape does not match a robot with " + std::to_string(d) + " joints");
  if (static_cast<int>(rest_->size()) + 1 > kMaxLayers || first_.w.rows() > kMaxWidth || d > kMaxInputs)
    throw InputError("c2g MLP is larger than the evaluator supports");
  long in = first_.w.rows();
  for (const auto& l : *rest_) {
    if (l.w.cols() != in || l.w.rows() > kMaxWidth || l.b.size() != l.w.rows())
      throw InputError("c2g MLP layers do not chain");
    in = l.w.rows();
  }
  goal_n_.resize(d);
  for (int j = 0; j < d; ++j)
    goal_n_[j] = static_cast<float>(2 * (goal_[j] - limits_[j].min) / (limits_[j].max - limits_[j].min) - 1);
}

std::size_t C2GFunction::own_bytes() const {
  return static_cast<std::size_t>(first_.w.size() + first_.b.size()) * sizeof(float) + sizeof(*this);
}

template <bool kGradient>
double C2GFunction::evaluate(const Config& q, Eigen::VectorXd* grad) const {
  const int d = static_cast<int>(limits_.size());
  float x[2 * kMaxInputs], g[2 * kMaxInputs], scratch[kMlpScratch];
  for (int j = 0; j < d; ++j) {
    const float qn = static_cast<float>(2 * (q[j] - limits_[j].min) / (limits_[j].max - limits_[j].min) - 1);
    x[j] = qn;
    x[d + j] = qn - goal_n_[j];
  }
  MlpView net;
  net.in = 2 * d;
  net.layers = static_cast<int>(rest_->size()) + 1;
  for (int i = 0; i < net.layers; ++i) {
    const Layer& l = i == 0 ? first_ : (*rest_)[static_cast<std::size_t>(i - 1)];
    net.w[i] = l.w.data();
    net.wc[i] = l.wc.size() == l.w.size() ? l.wc.data() : nullptr;
    net.b[i] = l.b.data();
    net.out[i] = static_cast<int>(l.w.rows());
  }
  const float v = mlp(net, x, kGradient ? g : nullptr, scratch);
  if (kGradient) {
    if (grad->size() != d) grad->resize(d);
    for (int j = 0; j < d; ++j)
      (*grad)[j] = static_cast<double>(g[j] + g[d + j]) * 2.0 / (limits_[j].max - limits_[j].min) * value_scale_;
  }
  return static_cast<double>(v) * value_scale_;
}

double C2GFunction::value(const Config& q) const { return evaluate<false>(q, nullptr); }

double C2GFunction::value_and_gradient(const Config& q, Eigen::VectorXd* grad) const { return evaluate<true>(q, grad); }

}  // namespace c2g
