// core/trig.h: sine and cosine of degrees, exact on quarter turns, and the batch form.
#include "dancecut/core/trig.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <numbers>
#include <random>
#include <vector>

namespace {

// Distance in units of the last place of the reference (at least the ulp of 1e-300).
double ulps(double got, double want) {
  const double ulp = std::max(std::abs(std::nextafter(want, 2.0 * want + 1.0) - want), 1e-300);
  return std::abs(got - want) / ulp;
}

}  // namespace

TEST(trig, sincos_deg_is_within_two_ulps_of_libm_and_exact_on_quarter_turns) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-720.0, 720.0);
  double worst = 0.0;
  for (int k = 0; k < 200000; ++k) {
    const double deg = k < 100000 ? u(rng) : u(rng) * 1e-6;  // also tiny angles
    const dancecut::sin_cos sc = dancecut::sincos_deg(deg);
    // long double libm as the reference: its radian conversion adds no error at this scale.
    const long double rad = static_cast<long double>(deg) * (std::numbers::pi_v<long double> / 180.0L);
    const double want_s = static_cast<double>(std::sin(rad));
    const double want_c = static_cast<double>(std::cos(rad));
    // Near a zero of sin or cos, compare absolutely (1 ulp of 1 scaled by the argument's rounding).
    const double es = std::abs(want_s) < 1e-3 ? std::abs(sc.sin - want_s) / 1.2e-16 : ulps(sc.sin, want_s);
    const double ec = std::abs(want_c) < 1e-3 ? std::abs(sc.cos - want_c) / 1.2e-16 : ulps(sc.cos, want_c);
    worst = std::max({worst, es, ec});
  }
  EXPECT_LT(worst, 2.5);
  for (int q = -12; q <= 12; ++q) {
    const dancecut::sin_cos sc = dancecut::sincos_deg(90.0 * q);
    const int m = ((q % 4) + 4) % 4;
    EXPECT_EQ(sc.sin, m == 1 ? 1.0 : m == 3 ? -1.0 : 0.0) << q;
    EXPECT_EQ(sc.cos, m == 0 ? 1.0 : m == 2 ? -1.0 : 0.0) << q;
  }
  // Past the exact reduction, libm takes over; NaN stays NaN.
  const dancecut::sin_cos big = dancecut::sincos_deg(1e20);
  EXPECT_NEAR(big.sin * big.sin + big.cos * big.cos, 1.0, 1e-12);
  EXPECT_TRUE(std::isnan(dancecut::sincos_deg(std::numeric_limits<double>::quiet_NaN()).sin));
}

TEST(trig, sincos_half_deg_batch_agrees_with_the_scalar_function) {
  // The batch (vectorised, maybe with FMA) against the scalar inline one: rounding only.
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-400.0, 400.0);
  for (std::size_t n : {0u, 1u, 3u, 7u, 8u, 72u, 1001u}) {
    std::vector<double> deg(n), s(n), c(n);
    for (double& d : deg) d = u(rng);
    if (n > 5) {
      deg[1] = 1e30;  // through libm
      deg[2] = std::numeric_limits<double>::quiet_NaN();
      deg[3] = 0.0;
      deg[4] = 180.0;
    }
    dancecut::sincos_half_deg(deg, s, c);
    for (std::size_t i = 0; i < n; ++i) {
      const dancecut::sin_cos want = dancecut::sincos_deg(0.5 * deg[i]);
      if (std::isnan(deg[i])) {
        EXPECT_TRUE(std::isnan(s[i]) && std::isnan(c[i]));
        continue;
      }
      EXPECT_NEAR(s[i], want.sin, 4e-16) << "n " << n << " i " << i << " deg " << deg[i];
      EXPECT_NEAR(c[i], want.cos, 4e-16) << "n " << n << " i " << i << " deg " << deg[i];
    }
    if (n > 5) {
      EXPECT_EQ(s[3], 0.0);
      EXPECT_EQ(c[3], 1.0);
      EXPECT_EQ(s[4], 1.0);  // sin 90 exactly
      EXPECT_EQ(c[4], 0.0);
    }
  }
}
