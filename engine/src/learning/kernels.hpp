#pragma once
// The HOF encoder's two heavy kernels and the cost-to-go MLP of the descent. On a CPU with AVX2 and FMA they run a
// build compiled for them (kernels_avx2.cpp); otherwise the baseline x86-64 build (kernels.cpp). Both builds compile
// kernels.inc; kernels_api.inc declares the kernels once for the dispatching functions here and for each build.
namespace c2g {

// The MLP kernel's limits and its view of the layers (see mlp() in kernels_api.inc).
constexpr int kMlpMaxLayers = 8;
constexpr int kMlpMaxWidth = 256;
constexpr int kMlpScratch = (kMlpMaxLayers + 2) * kMlpMaxWidth;
struct MlpView {
  const float* w[kMlpMaxLayers];
  const float* wc[kMlpMaxLayers] = {};  // the same weights column-major, where given: the ReLU's zeros are skipped
  const float* b[kMlpMaxLayers];
  int out[kMlpMaxLayers];
  int in = 0;
  int layers = 0;
};

// The kernels of the CPU in use.
#include "kernels_api.inc"

// The build in use on this CPU: "avx2+fma" or "baseline".
const char* kernel_build();

// Each build by name (tests compare them; avx2 exists where C2G_HAVE_AVX2_KERNELS is defined).
namespace baseline {
#include "kernels_api.inc"
}  // namespace baseline
namespace avx2 {
#include "kernels_api.inc"
}  // namespace avx2

}  // namespace c2g
