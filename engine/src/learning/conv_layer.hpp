#pragma once
// One 3x3 (2-D) or 3x3x3 (3-D) convolution with padding 1, stride 1 or 2, and a ReLU, in Eigen: the layers of the
// HOF encoder on the query path (hof_eigen.cpp). Activations are channels x positions matrices (column-major, so one
// position's channels are contiguous); positions run row-major over the grid, the first C-map axis slowest, as in
// PyTorch's N C D H W layout. Evaluated as im2col and one matrix product (kernels.hpp).
#include <Eigen/Core>
#include <array>
#include <vector>

#include "c2g/common/safetensors.hpp"

namespace c2g {

struct ConvGrid {
  std::array<int, 3> n{1, 1, 1};  // cells per axis; a 2-D grid has n[2] == 1
  int positions() const { return n[0] * n[1] * n[2]; }
};

class ConvLayer {
 public:
  // weight [out, in, 3, 3(, 3)] and bias [out] as PyTorch stores them; throws InputError on other shapes.
  ConvLayer(int dims, int stride, const MappedTensors::View& weight, const MappedTensors::View& bias,
            const std::string& name);
  int in_channels() const { return in_; }
  int out_channels() const { return out_; }
  ConvGrid output_grid(const ConvGrid& in) const;
  // x: in_channels() x in.positions(); writes ReLU(conv(x)) into y, out_channels() x output_grid(in).positions().
  // cols is scratch for the im2col matrix (grown as needed, so that a caller's buffers are reused).
  void forward(const float* x, const ConvGrid& in, float* y, std::vector<float>* cols) const;

 private:
  int dims_, stride_, in_, out_, taps_;
  Eigen::MatrixXf w_;  // out x (taps * in), columns ordered (tap, input channel) to match the im2col rows
  Eigen::VectorXf b_;
};

}  // namespace c2g
