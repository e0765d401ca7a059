#include "dancecut/core/trig.h"

#include <cassert>
#include <cmath>

namespace dancecut {

// Function multiversioning (GCC's target_clones, resolved once by an ifunc at load time) where
// the toolchain has it; elsewhere the portable loop, which compilers still vectorise for the
// baseline instruction set.
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && defined(__linux__) && \
    !defined(DANCECUT_NO_TARGET_CLONES)
#define DANCECUT_TARGET_CLONES __attribute__((target_clones("default", "arch=x86-64-v3", "arch=x86-64-v4")))
#else
#define DANCECUT_TARGET_CLONES
#endif

DANCECUT_TARGET_CLONES
void sincos_half_deg(std::span<const double> deg, std::span<double> sin_half, std::span<double> cos_half) {
  assert(sin_half.size() == deg.size() && cos_half.size() == deg.size());
  const std::size_t n = deg.size();
  const double* __restrict in = deg.data();
  double* __restrict so = sin_half.data();
  double* __restrict co = cos_half.data();
  for (std::size_t i = 0; i < n; ++i) {
    const sin_cos sc = sincos_deg_reduced(0.5 * in[i]);
    so[i] = sc.sin;
    co[i] = sc.cos;
  }
  // Angles too large for the reduction (or NaN) are rare: redo them through libm.
  for (std::size_t i = 0; i < n; ++i) {
    if (!(std::abs(0.5 * in[i]) < 0x1p50)) {
      const sin_cos sc = sincos_deg(0.5 * in[i]);
      so[i] = sc.sin;
      co[i] = sc.cos;
    }
  }
}

}  // namespace dancecut
