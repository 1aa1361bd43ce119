#include "conv_layer.hpp"

#include <algorithm>

#include "c2g/common/status.hpp"
#include "kernels.hpp"

namespace c2g {

ConvLayer::ConvLayer(int dims, int stride, const MappedTensors::View& weight, const MappedTensors::View& bias,
                     const std::string& name)
    : dims_(dims), stride_(stride) {
  const auto& s = weight.shape;
  if (s.size() != static_cast<std::size_t>(2 + dims) || bias.shape.size() != 1 || bias.shape[0] != s[0])
    throw InputError("tensor '" + name + "' is not a " + std::to_string(dims) + "-D convolution");
  for (int j = 0; j < dims; ++j)
    if (s[static_cast<std::size_t>(2 + j)] != 3) throw InputError("tensor '" + name + "' is not a 3-wide kernel");
  out_ = static_cast<int>(s[0]);
  in_ = static_cast<int>(s[1]);
  taps_ = dims == 2 ? 9 : 27;
  w_.resize(out_, taps_ * in_);
  for (int o = 0; o < out_; ++o)
    for (int c = 0; c < in_; ++c)
      for (int t = 0; t < taps_; ++t)
        w_(o, t * in_ + c) = weight.data[static_cast<std::size_t>((o * in_ + c) * taps_ + t)];
  b_ = Eigen::Map<const Eigen::VectorXf>(bias.data, out_);
}

ConvGrid ConvLayer::output_grid(const ConvGrid& in) const {
  ConvGrid g = in;
  for (int j = 0; j < dims_; ++j)
    g.n[static_cast<std::size_t>(j)] = (in.n[static_cast<std::size_t>(j)] - 1) / stride_ + 1;
  return g;
}

void ConvLayer::forward(const float* x, const ConvGrid& in, float* y, std::vector<float>* cols) const {
  const ConvGrid og = output_grid(in);
  const int k2 = dims_ == 3 ? 3 : 1;  // taps along the third axis
  if (in_ == 1 && stride_ == 1) {     // the first layer, on the C-map itself
    const std::array<int, 3> n = dims_ == 3 ? in.n : std::array<int, 3>{1, in.n[0], in.n[1]};
    const std::array<int, 3> taps = dims_ == 3 ? std::array<int, 3>{3, 3, 3} : std::array<int, 3>{1, 3, 3};
    const std::size_t need =
        static_cast<std::size_t>(out_) * n[2] + static_cast<std::size_t>(n[0] + taps[0] - 1) * (n[1] + 2) * (n[2] + 2);
    if (cols->size() < need) cols->resize(need);
    return conv_one_channel(x, n.data(), taps.data(), w_.data(), b_.data(), out_, y, cols->data());
  }
  const long rows = static_cast<long>(taps_) * in_;
  if (cols->size() < static_cast<std::size_t>(rows * og.positions()))
    cols->resize(static_cast<std::size_t>(rows * og.positions()));
  float* col = cols->data();
  for (int o0 = 0; o0 < og.n[0]; ++o0)
    for (int o1 = 0; o1 < og.n[1]; ++o1)
      for (int o2 = 0; o2 < og.n[2]; ++o2)
        for (int a = 0; a < 3; ++a) {
          const int i0 = o0 * stride_ - 1 + a;
          for (int b = 0; b < 3; ++b) {
            const int i1 = o1 * stride_ - 1 + b;
            for (int c = 0; c < k2; ++c, col += in_) {
              const int i2 = dims_ == 3 ? o2 * stride_ - 1 + c : o2;
              if (i0 < 0 || i1 < 0 || i2 < 0 || i0 >= in.n[0] || i1 >= in.n[1] || i2 >= in.n[2]) {
                for (int ch = 0; ch < in_; ++ch) col[ch] = 0.0f;  // zero padding
              } else {
                const float* src = x + static_cast<long>((i0 * in.n[1] + i1) * in.n[2] + i2) * in_;
                for (int ch = 0; ch < in_; ++ch) col[ch] = src[ch];
              }
            }
          }
        }
  matmul(w_.data(), cols->data(), y, out_, rows, og.positions());
  Eigen::Map<Eigen::MatrixXf> out(y, out_, og.positions());
  out = (out.colwise() + b_).cwiseMax(0.0f);
}

}  // namespace c2g
