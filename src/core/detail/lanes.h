// Loops over independent lanes (several tempi, phases or periods at once), written with the GCC and
// Clang vector extension and compiled for the baseline x86-64 and for AVX2, one picked at load time
// (GCC's target_clones, an ifunc). Only the lanes run side by side: each lane's arithmetic is the
// scalar code's, operation for operation, and AVX2 without FMA fuses no multiply-add, so every
// version gives the same bits as the plain loop.
#pragma once

namespace dancecut::detail {

// Four doubles, one per lane (a ymm register under AVX2, two xmm registers on the baseline).
using lanes4 = double __attribute__((vector_size(32)));

}  // namespace dancecut::detail

#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && defined(__linux__) && \
    !defined(DANCECUT_NO_TARGET_CLONES)
#define DANCECUT_AVX2_CLONES __attribute__((target_clones("default", "avx2")))
// A kernel written with AVX2 intrinsics (per-lane loads and shuffles the vector extension cannot
// express) is compiled under this attribute and called only when cpu_has_avx2(); its scalar twin
// otherwise.
#define DANCECUT_AVX2_KERNELS 1
#define DANCECUT_AVX2_TARGET __attribute__((target("avx2")))
namespace dancecut::detail {
inline bool cpu_has_avx2() {
  static const bool has = __builtin_cpu_supports("avx2");
  return has;
}
}  // namespace dancecut::detail
#else
#define DANCECUT_AVX2_CLONES
#define DANCECUT_AVX2_KERNELS 0
#endif
