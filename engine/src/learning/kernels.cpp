#include "kernels.hpp"

#include <Eigen/Core>
#include <algorithm>

namespace c2g {

namespace baseline {
#include "kernels.inc"
}  // namespace baseline

namespace {

bool use_avx2() {
#ifdef C2G_HAVE_AVX2_KERNELS
  static const bool yes = __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
  return yes;
#else
  return false;
#endif
}

}  // namespace

void matmul(const float* a, const float* b, float* c, long m, long k, long n) {
#ifdef C2G_HAVE_AVX2_KERNELS
  if (use_avx2()) return avx2::matmul(a, b, c, m, k, n);
#endif
  baseline::matmul(a, b, c, m, k, n);
}

void conv_one_channel(const float* x, const int* n, const int* taps, const float* w, const float* b, int out, float* y,
                      float* scratch) {
#ifdef C2G_HAVE_AVX2_KERNELS
  if (use_avx2()) return avx2::conv_one_channel(x, n, taps, w, b, out, y, scratch);
#endif
  baseline::conv_one_channel(x, n, taps, w, b, out, y, scratch);
}

float mlp(const MlpView& net, const float* x, float* grad, float* scratch) {
#ifdef C2G_HAVE_AVX2_KERNELS
  if (use_avx2()) return avx2::mlp(net, x, grad, scratch);
#endif
  return baseline::mlp(net, x, grad, scratch);
}

const char* kernel_build() { return use_avx2() ? "avx2+fma" : "baseline"; }

}  // namespace c2g
