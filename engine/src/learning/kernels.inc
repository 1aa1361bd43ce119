// The kernels of kernels.hpp, compiled twice: by kernels.cpp (baseline) and by kernels_avx2.cpp (-mavx2 -mfma), each
// inside a namespace of its own. No include guard: each includer includes it once. Needs <Eigen/Core>, <algorithm>
// (and <immintrin.h> in the avx2 build).

void matmul(const float* a, const float* b, float* c, long m, long k, long n) {
  using Matrix = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic>;
  Eigen::Map<Matrix>(c, m, n).noalias() = Eigen::Map<const Matrix>(a, m, k) * Eigen::Map<const Matrix>(b, k, n);
}

void conv_dense_channel(const float* x, const int* n, const int* taps, const float* w, const float* b, int out,
                        float* y, float* scratch) {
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

// A 0/1 input (a C-map) needs no products: along the last kernel axis the three taps read a 3-bit pattern, and the
// sum of a kernel row's weights over its set taps is looked up, so each output is the bias plus one table row per
// kernel row (9 vector adds of `out` floats where the dense loop does 27 multiply-adds).
constexpr int kBinaryMaxOut = 64;

void conv_binary_channel(const float* x, const int* n, const int* taps, const float* w, const float* b, int out,
                         float* y, float* scratch) {
  int p[3];
  for (int j = 0; j < 3; ++j) p[j] = n[j] + taps[j] - 1;
  const int rows = taps[0] * taps[1];  // kernel rows along the last axis
  float table[9 * 8 * kBinaryMaxOut];  // [row][pattern][out]
  for (int r = 0; r < rows; ++r)
    for (int pattern = 0; pattern < 8; ++pattern) {
      float* t = table + (r * 8 + pattern) * out;
      std::fill(t, t + out, 0.0f);
      for (int e = 0; e < 3; ++e)
        if (pattern >> e & 1)
          for (int o = 0; o < out; ++o) t[o] += w[static_cast<long>(r * 3 + e) * out + o];
    }
  auto* pad = reinterpret_cast<unsigned char*>(scratch);  // the input's bits with a zero border, one byte each
  std::fill(pad, pad + static_cast<long>(p[0]) * p[1] * p[2], static_cast<unsigned char>(0));
  const int o0 = taps[0] / 2, o1 = taps[1] / 2;
  for (int i = 0; i < n[0]; ++i)
    for (int j = 0; j < n[1]; ++j) {
      const float* src = x + (static_cast<long>(i) * n[1] + j) * n[2];
      unsigned char* dst = pad + (static_cast<long>(i + o0) * p[1] + j + o1) * p[2] + 1;
      for (int k = 0; k < n[2]; ++k) dst[k] = src[k] != 0.0f;
    }
  for (int i = 0; i < n[0]; ++i)
    for (int j = 0; j < n[1]; ++j) {
      float* yrow = y + (static_cast<long>(i) * n[1] + j) * n[2] * out;
      for (int k = 0; k < n[2]; ++k) std::copy(b, b + out, yrow + static_cast<long>(k) * out);
      for (int a = 0; a < taps[0]; ++a)
        for (int c = 0; c < taps[1]; ++c) {
          const unsigned char* row = pad + (static_cast<long>(i + a) * p[1] + j + c) * p[2];
          const float* t = table + (a * taps[1] + c) * 8 * out;
          for (int k = 0; k < n[2]; ++k) {
            const float* add = t + (row[k] | row[k + 1] << 1 | row[k + 2] << 2) * out;
            float* dst = yrow + static_cast<long>(k) * out;
            for (int o = 0; o < out; ++o) dst[o] += add[o];  // contiguous: vectorised
          }
        }
      for (long k = 0; k < static_cast<long>(n[2]) * out; ++k) yrow[k] = std::max(yrow[k], 0.0f);
    }
}

void conv_one_channel(const float* x, const int* n, const int* taps, const float* w, const float* b, int out, float* y,
                      float* scratch) {
  const long cells = static_cast<long>(n[0]) * n[1] * n[2];
  const bool binary = std::all_of(x, x + cells, [](float v) { return v == 0.0f || v == 1.0f; });
  if (binary && taps[2] == 3 && taps[0] * taps[1] <= 9 && out <= kBinaryMaxOut)
    return conv_binary_channel(x, n, taps, w, b, out, y, scratch);
  conv_dense_channel(x, n, taps, w, b, out, y, scratch);
}

// y = b + sum over the k < m with x[k] != 0 of x[k] * column k of the column-major n x m matrix w (b may be null: 0).
// Behind a ReLU about half of a layer's inputs (and of the gradient's entries) are zero, and their columns are
// skipped. In the avx2 build the outputs are summed in blocks of 32 held in four AVX registers while the columns
// stream past (written with intrinsics: GCC keeps neither a plain loop's nor a vector type's sums in registers here).
void sparse_product(const float* w, const float* x, const float* b, float* y, int n, int m) {
  int nz[kMlpMaxWidth];
  int count = 0;
  for (int k = 0; k < m; ++k)
    if (x[k] != 0.0f) nz[count++] = k;
  int o0 = 0;
#if defined(__AVX2__) && defined(__FMA__)
  for (; o0 + 32 <= n; o0 += 32) {
    __m256 a0 = _mm256_setzero_ps(), a1 = a0, a2 = a0, a3 = a0;
    if (b) {
      a0 = _mm256_loadu_ps(b + o0);
      a1 = _mm256_loadu_ps(b + o0 + 8);
      a2 = _mm256_loadu_ps(b + o0 + 16);
      a3 = _mm256_loadu_ps(b + o0 + 24);
    }
    for (int t = 0; t < count; ++t) {
      const __m256 s = _mm256_set1_ps(x[nz[t]]);
      const float* col = w + static_cast<long>(nz[t]) * n + o0;
      a0 = _mm256_fmadd_ps(s, _mm256_loadu_ps(col), a0);
      a1 = _mm256_fmadd_ps(s, _mm256_loadu_ps(col + 8), a1);
      a2 = _mm256_fmadd_ps(s, _mm256_loadu_ps(col + 16), a2);
      a3 = _mm256_fmadd_ps(s, _mm256_loadu_ps(col + 24), a3);
    }
    _mm256_storeu_ps(y + o0, a0);
    _mm256_storeu_ps(y + o0 + 8, a1);
    _mm256_storeu_ps(y + o0 + 16, a2);
    _mm256_storeu_ps(y + o0 + 24, a3);
  }
#endif
  for (; o0 < n; ++o0) {
    float sum = b ? b[o0] : 0.0f;
    for (int t = 0; t < count; ++t) sum += x[nz[t]] * w[static_cast<long>(nz[t]) * n + o0];
    y[o0] = sum;
  }
}

float mlp(const MlpView& net, const float* x, float* grad, float* scratch) {
  using RowMajor = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  using Vector = Eigen::Matrix<float, Eigen::Dynamic, 1>;
  const int last = net.layers - 1;
  auto in_of = [&](int i) { return i == 0 ? net.in : net.out[i - 1]; };
  // pre[i]: layer i's pre-activations, one after the other in scratch.
  float* pre[kMlpMaxLayers];
  pre[0] = scratch;
  for (int i = 1; i < net.layers; ++i) pre[i] = pre[i - 1] + net.out[i - 1];
  float* spare = pre[last] + net.out[last];
  // The first layer's inputs are dense (the configuration and its offset from the goal).
  Eigen::Map<Vector>(pre[0], net.out[0]).noalias() =
      Eigen::Map<const RowMajor>(net.w[0], net.out[0], net.in) * Eigen::Map<const Vector>(x, net.in) +
      Eigen::Map<const Vector>(net.b[0], net.out[0]);
  for (int i = 1; i < net.layers; ++i) {
    float* act = spare;
    for (int k = 0; k < net.out[i - 1]; ++k) act[k] = std::max(pre[i - 1][k], 0.0f);
    if (net.wc[i]) {
      sparse_product(net.wc[i], act, net.b[i], pre[i], net.out[i], net.out[i - 1]);
    } else {
      Eigen::Map<Vector>(pre[i], net.out[i]).noalias() =
          Eigen::Map<const RowMajor>(net.w[i], net.out[i], in_of(i)) * Eigen::Map<const Vector>(act, in_of(i)) +
          Eigen::Map<const Vector>(net.b[i], net.out[i]);
    }
  }
  const float value = pre[last][0];
  if (!grad) return value;
  // Back-propagation of the single output through the ReLUs: g <- W_i^T (g .* [pre_i > 0]), from the output layer's
  // row down to the input. W_i^T is column-major where W_i is row-major: its columns are W_i's rows.
  if (last == 0) {  // one linear layer: its row is the gradient
    std::copy(net.w[0], net.w[0] + net.in, grad);
    return value;
  }
  float* g = spare;
  float* h = spare + kMlpMaxWidth;
  std::copy(net.w[last], net.w[last] + net.out[last - 1], g);
  for (int i = last - 1; i >= 0; --i) {
    const int n = net.out[i];
    for (int k = 0; k < n; ++k) g[k] = pre[i][k] > 0.0f ? g[k] : 0.0f;
    sparse_product(net.w[i], g, nullptr, i == 0 ? grad : h, in_of(i), n);
    std::swap(g, h);
  }
  return value;
}
