// Sine and cosine of an angle in degrees, inline, for the per-channel rotations of forward
// kinematics (every rotation channel of every frame needs one pair: a 10-minute take at 40 fps
// with 69 rotation channels is 1.7 million pairs).
//
// Why not std::sin/std::cos: a libm call handles any radian argument (Payne-Hanek reduction for
// huge ones), cannot be inlined and cannot be vectorised without -ffast-math; it was the largest
// single cost of `segment` after parsing (docs/performance.md). SLEEF (Debian's libsleef) has
// vector sin/cos, but only per instruction set, with its own types, for a loop this small. BVH
// angles are degrees, so the reduction here is exact: the nearest multiple of 90 degrees is
// subtracted with no rounding, leaving |r| <= 45 degrees, which is converted to radians (one
// rounding) and fed to the fdlibm kernels __kernel_sin / __kernel_cos (Sun Microsystems, 1993:
// "Permission to use, copy, modify, and distribute this software is freely granted, provided that
// this notice is preserved"), minimax polynomials on [-pi/4, pi/4] with error under 2^-58. The
// result is within 2 ulps of the true value (tested against long double libm in
// tests/unit/core/core_test.cpp) and exact at every multiple of 90 degrees (sin 180 deg = 0,
// where std::sin(pi) gives 1.2e-16).
#pragma once

#include <cmath>
#include <cstddef>
#include <numbers>
#include <span>

namespace dancecut {

struct sin_cos {
  double sin;
  double cos;
};

// sin and cos of `deg` degrees for |deg| < 2^50 (beyond, a double has no fraction left), with no
// branch at all, so loops over it vectorise.
inline sin_cos sincos_deg_reduced(double deg) {
  // Nearest quarter turn without std::nearbyint (a libm call below SSE4.1): adding and
  // subtracting 1.5 * 2^52 rounds to the nearest integer in the default rounding mode for
  // |t| < 2^51 (compilers may not fold it without -ffast-math). Then r_deg = deg - 90 q is exact:
  // 90 q is an integer under 2^57 and the difference, at most 45 in magnitude, is a multiple of
  // deg's ulp.
  constexpr double k_round = 0x1.8p52;
  const double t = deg * (1.0 / 90.0);
  const double q = (t + k_round) - k_round;
  const double r_deg = deg - 90.0 * q;
  const double x = r_deg * (std::numbers::pi / 180.0);
  const double z = x * x;
  // fdlibm __kernel_sin (S1..S6) and __kernel_cos (C1..C6), tail argument y = 0.
  const double s = x + x * z * (-1.66666666666666324348e-01 +
                                z * (8.33333333332248946124e-03 +
                                     z * (-1.98412698298579493134e-04 +
                                          z * (2.75573137070700676789e-06 +
                                               z * (-2.50507602534068634195e-08 + z * 1.58969099521155010221e-10)))));
  const double cz = z * z * (4.16666666666666019037e-02 +
                             z * (-1.38888888888741095749e-03 +
                                  z * (2.48015872894767294178e-05 +
                                       z * (-2.75573143513906633035e-07 +
                                            z * (2.08757232129817482790e-09 + z * -1.13596475577881948265e-11)))));
  // cos = 1 - (z/2 - cz), with fdlibm's split so the subtraction stays exact.
  const double hz = 0.5 * z;
  const double w = 1.0 - hz;
  const double c = w + (((1.0 - w) - hz) + cz);
  // q mod 4 in doubles (integer conversions of packed doubles need AVX-512): floor(q / 4) by the
  // same rounding of q/4 - 3/8, whose fraction is never 1/2. Then rotate (s, c) by m quarter
  // turns: odd m swaps sine and cosine, m = 2, 3 negate the sine, m = 1, 2 the cosine.
  const double m = q - 4.0 * (((0.25 * q - 0.375) + k_round) - k_round);
  const bool odd = m == 1.0 || m == 3.0;
  const double so = odd ? c : s;
  const double co = odd ? s : c;
  return {m >= 2.0 ? -so : so, (m == 1.0 || m == 2.0) ? -co : co};
}

// sin and cos of `deg` degrees. Any input: NaN and infinities give NaN.
inline sin_cos sincos_deg(double deg) {
  if (std::abs(deg) < 0x1p50) return sincos_deg_reduced(deg);
  const double rad = deg * (std::numbers::pi / 180.0);
  return {std::sin(rad), std::cos(rad)};
}

// sin and cos of half of every value of `deg` (degrees), into sin_half and cos_half (same size
// as deg): the half-angles a rotation channel's quaternion needs, for a whole block of frames at
// once. The loop is the same arithmetic as sincos_deg, without branches, so the compiler
// vectorises it; on x86-64 with GCC it is also compiled for AVX2+FMA and AVX-512 and the best
// one is picked when the program loads (results then differ from sincos_deg by rounding only).
void sincos_half_deg(std::span<const double> deg, std::span<double> sin_half, std::span<double> cos_half);

}  // namespace dancecut
