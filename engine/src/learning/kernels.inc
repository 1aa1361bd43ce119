// The kernels of kernels.hpp, compiled twice: by kernels.cpp (baseline) and by kernels_avx2.cpp (-mavx2 -mfma), each
// inside a namespace of its own. No include guard: each includer includes it once. Needs <Eigen/Core>, <algorithm>.

void matmul(const float* a, const float* b, float* c, long m, long k, long n) {
  using Matrix = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic>;
  Eigen::Map<Matrix>(c, m, n).noalias() = Eigen::Map<const Matrix>(a, m, k) * Eigen::Map<const Matrix>(b, k, n);
}

void conv_one_channel(const float* x, const int* n, const int* taps, const float* w, const float* b, int out, float* y,
                      float* scratch) {
  int p[3];  // the padded grid's extents
  for (int j = 0; j < 3; ++j) p[j] = n[j] + taps[j] - 1;
  float* row_acc = scratch;  // out x n[2]: one output row, channel-first, in L1 over the taps
  float* pad = scratch + static_cast<long>(out) * n[2];  // the input with a zero border on the kernel's axes
  std::fill(pad, pad + static_cast<long>(p[0]) * p[1] * p[2], 0.0f);
  const int o0 = taps[0] / 2, o1 = taps[1] / 2, o2 = taps[2] / 2;
  for (int i = 0; i < n[0]; ++i)
    for (int j = 0; j < n[1]; ++j)
      std::copy(x + (static_cast<long>(i) * n[1] + j) * n[2], x + (static_cast<long>(i) * n[1] + j + 1) * n[2],
                pad + (static_cast<long>(i + o0) * p[1] + j + o1) * p[2] + o2);
  for (int i = 0; i < n[0]; ++i)
    for (int j = 0; j < n[1]; ++j) {
      for (int o = 0; o < out; ++o) std::fill(row_acc + o * n[2], row_acc + (o + 1) * n[2], b[o]);
      int t = 0;
      for (int a = 0; a < taps[0]; ++a)
        for (int c = 0; c < taps[1]; ++c)
          for (int e = 0; e < taps[2]; ++e, ++t) {
            const float* row = pad + (static_cast<long>(i + a) * p[1] + j + c) * p[2] + e;
            for (int o = 0; o < out; ++o) {
              const float wt = w[static_cast<long>(t) * out + o];
              float* dst = row_acc + o * n[2];
              for (int k = 0; k < n[2]; ++k) dst[k] += wt * row[k];  // contiguous: vectorised
            }
          }
      float* yrow = y + (static_cast<long>(i) * n[1] + j) * n[2] * out;
      for (int k = 0; k < n[2]; ++k)
        for (int o = 0; o < out; ++o) yrow[k * out + o] = std::max(row_acc[o * n[2] + k], 0.0f);
    }
}
