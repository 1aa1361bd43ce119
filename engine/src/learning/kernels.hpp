#pragma once
// The HOF encoder's two heavy kernels. On a CPU with AVX2 and FMA they run a build compiled for them
// (kernels_avx2.cpp); otherwise the baseline x86-64 build (kernels.cpp). Both builds compile kernels.inc.
namespace c2g {

// C = A * B for column-major float matrices (Eigen's blocked product); a: m x k, b: k x n, c: m x n (written).
void matmul(const float* a, const float* b, float* c, long m, long k, long n);

// A convolution of one input channel with padding 1 and stride 1, direct rather than im2col + product (an im2col
// matrix of one channel is 27 single floats a position). x: the grid n[0] x n[1] x n[2], row-major; taps[j] is 3 on
// the kernel's axes and 1 elsewhere (a 2-D grid is passed as 1 x n0 x n1); w: out x taps, column-major (PyTorch's
// kernel order); b: out. Writes ReLU(conv) into y: out x positions, column-major (channels-last). scratch: at least
// out * n[2] + the padded grid's size floats.
void conv_one_channel(const float* x, const int* n, const int* taps, const float* w, const float* b, int out, float* y,
                      float* scratch);

// The build in use on this CPU: "avx2+fma" or "baseline".
const char* kernel_build();

}  // namespace c2g
