// The network kernels (engine/src/learning/kernels.inc), each build this CPU can run (baseline always, AVX2 + FMA
// where the CPU has them), against plain double-precision loops written here: the one-channel convolution on 0/1 grids
// (its table path) and on other values (its multiply-add path), 2-D and 3-D, and the cost-to-go MLP's value and
// back-propagated gradient.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "kernels.hpp"

namespace c2g {

namespace {

using Conv = void (*)(const float*, const int*, const int*, const float*, const float*, int, float*, float*);
using Mlp = float (*)(const MlpView&, const float*, float*, float*);
struct Build {
  const char* name;
  Conv conv;
  Mlp mlp;
};

std::vector<Build> builds() {
  std::vector<Build> out{{"baseline", baseline::conv_one_channel, baseline::mlp}};
#ifdef C2G_HAVE_AVX2_KERNELS
  if (__builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma"))
    out.push_back({"avx2+fma", avx2::conv_one_channel, avx2::mlp});
#endif
  return out;
}

// ReLU(b + sum over the 3-wide (on the axes where taps is 3) zero-padded neighbourhood of w * x), channels last.
std::vector<double> reference_conv(const std::vector<float>& x, const int* n, const int* taps,
                                   const std::vector<float>& w, const std::vector<float>& b, int out) {
  std::vector<double> y(static_cast<std::size_t>(n[0] * n[1] * n[2] * out));
  for (int i = 0; i < n[0]; ++i)
    for (int j = 0; j < n[1]; ++j)
      for (int k = 0; k < n[2]; ++k)
        for (int o = 0; o < out; ++o) {
          double s = b[static_cast<std::size_t>(o)];
          int t = 0;
          for (int a = 0; a < taps[0]; ++a)
            for (int c = 0; c < taps[1]; ++c)
              for (int e = 0; e < taps[2]; ++e, ++t) {
                const int u = i + a - taps[0] / 2, v = j + c - taps[1] / 2, z = k + e - taps[2] / 2;
                if (u < 0 || v < 0 || z < 0 || u >= n[0] || v >= n[1] || z >= n[2]) continue;
                s += static_cast<double>(w[static_cast<std::size_t>(t * out + o)]) *
                     x[static_cast<std::size_t>((u * n[1] + v) * n[2] + z)];
              }
          y[static_cast<std::size_t>(((i * n[1] + j) * n[2] + k) * out + o)] = std::max(s, 0.0);
        }
  return y;
}

TEST(Kernels, OneChannelConvolutionMatchesPlainLoops) {
  std::mt19937 rng(11);
  std::normal_distribution<float> normal(0.0f, 0.5f);
  struct Case {
    std::array<int, 3> n, taps;
  };
  for (const Case& cs : {Case{{1, 17, 23}, {1, 3, 3}}, Case{{9, 7, 12}, {3, 3, 3}}})
    for (const bool binary : {true, false})
      for (const Build& build : builds()) {
        const int out = 16, cells = cs.n[0] * cs.n[1] * cs.n[2], taps = cs.taps[0] * cs.taps[1] * cs.taps[2];
        std::vector<float> x(static_cast<std::size_t>(cells)), w(static_cast<std::size_t>(taps * out)),
            b(static_cast<std::size_t>(out));
        std::bernoulli_distribution occupied(0.4);
        for (auto& v : x) v = binary ? (occupied(rng) ? 1.0f : 0.0f) : normal(rng);
        for (auto& v : w) v = normal(rng);
        for (auto& v : b) v = normal(rng);
        std::vector<float> y(static_cast<std::size_t>(cells * out), -1.0f),
            scratch(static_cast<std::size_t>(out * cs.n[2] + (cs.n[0] + 2) * (cs.n[1] + 2) * (cs.n[2] + 2)));
        build.conv(x.data(), cs.n.data(), cs.taps.data(), w.data(), b.data(), out, y.data(), scratch.data());
        const auto expected = reference_conv(x, cs.n.data(), cs.taps.data(), w, b, out);
        double worst = 0;
        int positive = 0;
        for (std::size_t i = 0; i < y.size(); ++i) {
          worst = std::max(worst, std::abs(y[i] - expected[i]));
          positive += expected[i] > 0;
        }
        EXPECT_LE(worst, 1e-5) << build.name << (binary ? " 0/1 input " : " real input ") << taps << " taps";
        EXPECT_GT(positive, static_cast<int>(y.size()) / 4) << "the ReLU should not hide the comparison";
      }
}

// A random MLP (in -> widths..., one output) in double, its value and its gradient by plain back-propagation.
struct ReferenceMlp {
  std::vector<std::vector<float>> w, b;  // w[i]: out x in row-major
  std::vector<int> width;                // width[0] = inputs
  double value(const std::vector<float>& x, std::vector<double>* grad) const {
    std::vector<std::vector<double>> pre;
    std::vector<double> a(x.begin(), x.end());
    for (std::size_t l = 0; l < w.size(); ++l) {
      std::vector<double> z(static_cast<std::size_t>(width[l + 1]));
      for (int o = 0; o < width[l + 1]; ++o) {
        double s = b[l][static_cast<std::size_t>(o)];
        for (int i = 0; i < width[l]; ++i)
          s += static_cast<double>(w[l][static_cast<std::size_t>(o * width[l] + i)]) * a[static_cast<std::size_t>(i)];
        z[static_cast<std::size_t>(o)] = s;
      }
      pre.push_back(z);
      a = z;
      if (l + 1 < w.size())
        for (auto& v : a) v = std::max(v, 0.0);
    }
    std::vector<double> g{1.0};
    for (std::size_t l = w.size(); l-- > 0;) {
      std::vector<double> next(static_cast<std::size_t>(width[l]), 0.0);
      for (int o = 0; o < width[l + 1]; ++o) {
        const bool open = l + 1 == w.size() || pre[l][static_cast<std::size_t>(o)] > 0;
        if (!open) continue;
        for (int i = 0; i < width[l]; ++i)
          next[static_cast<std::size_t>(i)] +=
              g[static_cast<std::size_t>(o)] * w[l][static_cast<std::size_t>(o * width[l] + i)];
      }
      g = next;
    }
    *grad = g;
    return a[0];
  }
};

TEST(Kernels, MlpValueAndGradientMatchPlainBackPropagation) {
  std::mt19937 rng(12);
  for (const std::vector<int>& width :
       {std::vector<int>{4, 128, 128, 128, 1}, std::vector<int>{6, 37, 64, 1}, std::vector<int>{5, 1}}) {
    ReferenceMlp ref;
    ref.width = width;
    for (std::size_t l = 0; l + 1 < width.size(); ++l) {
      std::normal_distribution<float> normal(0.0f, 1.0f / std::sqrt(static_cast<float>(width[l])));
      ref.w.emplace_back(static_cast<std::size_t>(width[l] * width[l + 1]));
      ref.b.emplace_back(static_cast<std::size_t>(width[l + 1]));
      for (auto& v : ref.w.back()) v = normal(rng);
      for (auto& v : ref.b.back()) v = 0.5f * normal(rng);
    }
    MlpView net;
    net.in = width[0];
    net.layers = static_cast<int>(ref.w.size());
    for (int l = 0; l < net.layers; ++l) {
      net.w[l] = ref.w[static_cast<std::size_t>(l)].data();
      net.b[l] = ref.b[static_cast<std::size_t>(l)].data();
      net.out[l] = width[static_cast<std::size_t>(l) + 1];
    }
    // The same net with column-major copies of the layers after the first (the product that skips the ReLU's zeros).
    std::vector<std::vector<float>> columns(ref.w.size());
    MlpView sparse = net;
    for (int l = 1; l < net.layers; ++l) {
      const int out = width[static_cast<std::size_t>(l) + 1], in = width[static_cast<std::size_t>(l)];
      auto& c = columns[static_cast<std::size_t>(l)];
      c.resize(static_cast<std::size_t>(out * in));
      for (int o = 0; o < out; ++o)
        for (int i = 0; i < in; ++i)
          c[static_cast<std::size_t>(i * out + o)] =
              ref.w[static_cast<std::size_t>(l)][static_cast<std::size_t>(o * in + i)];
      sparse.wc[l] = c.data();
    }
    for (const Build& build : builds())
      for (const MlpView* view : {&net, &sparse}) {
        std::uniform_real_distribution<float> uni(-1.0f, 1.0f);
        double worst_value = 0, worst_grad = 0, largest_grad = 0;
        for (int t = 0; t < 50; ++t) {
          std::vector<float> x(static_cast<std::size_t>(width[0]));
          for (auto& v : x) v = uni(rng);
          std::vector<double> expected_grad;
          const double expected = ref.value(x, &expected_grad);
          std::vector<float> grad(x.size()), scratch(kMlpScratch);
          const float v = build.mlp(*view, x.data(), grad.data(), scratch.data());
          EXPECT_EQ(build.mlp(*view, x.data(), nullptr, scratch.data()), v)
              << "the value does not depend on the gradient";
          worst_value = std::max(worst_value, std::abs(v - expected));
          for (std::size_t i = 0; i < x.size(); ++i) {
            worst_grad = std::max(worst_grad, std::abs(grad[i] - expected_grad[i]));
            largest_grad = std::max(largest_grad, std::abs(expected_grad[i]));
          }
        }
        const std::string which = std::string(build.name) + (view == &sparse ? ", column-major layers" : "");
        EXPECT_LE(worst_value, 1e-4) << which;
        EXPECT_LE(worst_grad, 1e-4) << which;
        EXPECT_GT(largest_grad, 0.05) << "the gradient compared is not near zero";
      }
  }
}

}  // namespace
}  // namespace c2g
