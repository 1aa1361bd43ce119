// kernels.inc compiled with -mavx2 -mfma (engine/CMakeLists.txt), called only where the CPU has both. Eigen's
// namespace is renamed in this file alone, so that its template instances, built for AVX2 here, cannot be merged by
// the linker with the baseline instances of the rest of the engine (they share names otherwise, and the linker keeps
// one). Nothing with Eigen types crosses this file's interface: plain pointers only.
#include "kernels.hpp"  // plain types only

#define Eigen c2g_eigen_avx2
#include <immintrin.h>

#include <Eigen/Core>
#include <algorithm>

namespace c2g::avx2 {
#include "kernels.inc"
}  // namespace c2g::avx2
