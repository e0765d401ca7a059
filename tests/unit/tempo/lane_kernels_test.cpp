// The tempo stage's lane kernels (src/tempo/detail/lane_kernels.h): several lanes at once give,
// bit for bit, the numbers of the scalar loop one lane at a time, and those numbers are what the
// kernels claim (Fourier sums; the comb's best grid).
#include "tempo/detail/lane_kernels.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <numbers>
#include <random>
#include <vector>

namespace dancecut {
namespace {

using detail::k_phasor_lanes;

std::vector<double> random_signal(std::size_t n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<double> v(n);
  for (double& x : v) x = u(rng);
  return v;
}

TEST(phasor_sums, lanes_equal_the_scalar_recursion_and_the_fourier_sums) {
  const std::vector<double> v = random_signal(800, 7);
  double c[k_phasor_lanes], s[k_phasor_lanes], w[k_phasor_lanes], re[k_phasor_lanes], im[k_phasor_lanes];
  for (std::size_t k = 0; k < k_phasor_lanes; ++k) {
    w[k] = 2.0 * std::numbers::pi * (1.0 + 0.37 * static_cast<double>(k)) / 100.0;  // 1 to 5 Hz at 100 Hz
    c[k] = std::cos(w[k]);
    s[k] = std::sin(w[k]);
  }
  detail::phasor_sums(v.data(), v.size(), c, s, re, im);
  for (std::size_t k = 0; k < k_phasor_lanes; ++k) {
    double sre = 0.0, sim = 0.0, pr = 1.0, pi = 0.0, dre = 0.0, dim = 0.0;
    for (std::size_t i = 0; i < v.size(); ++i) {
      sre += v[i] * pr;
      sim -= v[i] * pi;
      const double npr = pr * c[k] - pi * s[k];
      pi = pr * s[k] + pi * c[k];
      pr = npr;
      dre += v[i] * std::cos(static_cast<double>(i) * w[k]);
      dim -= v[i] * std::sin(static_cast<double>(i) * w[k]);
    }
    EXPECT_EQ(re[k], sre) << "lane " << k;
    EXPECT_EQ(im[k], sim) << "lane " << k;
    EXPECT_NEAR(re[k], dre, 1e-9) << "lane " << k;
    EXPECT_NEAR(im[k], dim, 1e-9) << "lane " << k;
  }
}

// The comb search written one phase at a time, as its contract says.
detail::comb_best comb_reference(const std::vector<double>& sm, const novelty_envelope& env,
                                 const std::vector<double>& periods, double from_s, double end_s) {
  const double last = static_cast<double>(sm.size() - 1);
  auto value_at = [&](double t) {
    const double x = (t - env.start_s) * env.rate_hz;
    if (x < 0.0 || x > last) return 0.0;
    const auto i0 = static_cast<std::size_t>(x);
    const std::size_t i1 = std::min(sm.size() - 1, i0 + 1);
    const double f = x - static_cast<double>(i0);
    return (1.0 - f) * sm[i0] + f * sm[i1];
  };
  detail::comb_best best;
  for (const double p : periods) {
    for (double ph = 0.0; ph < p; ph += 0.005) {
      double acc = 0.0;
      std::size_t count = 0;
      for (double t = from_s + ph; t <= end_s; t += p) {
        acc += value_at(t);
        ++count;
      }
      const double mean = count > 0 ? acc / static_cast<double>(count) : 0.0;
      if (mean > best.value) best = {mean, p, from_s + ph};
    }
  }
  return best;
}

// An envelope of n samples at 100 Hz from start_s: noise in [0, 0.2] (seed) plus a hit of 1 every
// `every` s from first_s.
novelty_envelope hits_envelope(std::size_t n, unsigned seed, double start_s, double first_s, double every) {
  novelty_envelope env;
  env.rate_hz = 100.0;
  env.start_s = start_s;
  env.values = random_signal(n, seed);
  for (double& x : env.values) x = 0.1 * (x + 1.0);
  for (double t = first_s; t < start_s + static_cast<double>(n) / env.rate_hz; t += every) {
    const auto i = static_cast<std::size_t>(std::lround((t - env.start_s) * env.rate_hz));
    if (i < n) env.values[i] += 1.0;
  }
  return env;
}

TEST(comb_search, lanes_equal_one_phase_at_a_time) {
  // A 60 s envelope at 100 Hz with hits every 0.47 s from 1.23 s, plus noise; periods around it.
  const novelty_envelope env = hits_envelope(6000, 3, 0.4, 1.23, 0.47);
  const std::vector<double>& sm = env.values;
  std::vector<double> periods;
  for (double bpm = 60.0 / 0.47 * 0.98; bpm <= 60.0 / 0.47 * 1.02; bpm += 0.02) periods.push_back(60.0 / bpm);
  // from_s before the envelope and end_s past it: lanes read outside it at both ends.
  for (const auto& [from_s, end_s] : {std::pair{0.9, 59.9}, std::pair{0.1, 61.0}}) {
    const detail::comb_best got = detail::comb_search(sm, env, periods, 0, periods.size(), from_s, end_s);
    const detail::comb_best want = comb_reference(sm, env, periods, from_s, end_s);
    EXPECT_EQ(got.value, want.value) << from_s;
    EXPECT_EQ(got.period, want.period) << from_s;
    EXPECT_EQ(got.phase_s, want.phase_s) << from_s;
    EXPECT_NEAR(got.period, 0.47, 0.002) << "the comb finds the hits' period";
    const double beats = (got.phase_s - 1.23) / got.period;
    EXPECT_NEAR(beats, std::round(beats), 0.05) << "and their phase";
  }
}

TEST(comb_search, per_period_bests_are_each_periods_own_search) {
  const novelty_envelope env = hits_envelope(2000, 5, 0.0, 0.8, 0.4);
  const std::vector<double>& sm = env.values;
  std::vector<double> periods;
  for (double bpm = 147.0; bpm <= 153.0; bpm += 0.02) periods.push_back(60.0 / bpm);
  std::vector<detail::comb_best> per;
  const detail::comb_best best = detail::comb_search(sm, env, periods, 3, periods.size(), 0.5, 19.5, &per);
  ASSERT_EQ(per.size(), periods.size() - 3);
  double top = -1.0;
  for (std::size_t q = 3; q < periods.size(); q += 37) {
    const detail::comb_best one = detail::comb_search(sm, env, periods, q, q + 1, 0.5, 19.5);
    EXPECT_EQ(per[q - 3].value, one.value) << q;
    EXPECT_EQ(per[q - 3].period, one.period) << q;
    EXPECT_EQ(per[q - 3].phase_s, one.phase_s) << q;
  }
  for (const detail::comb_best& b : per) top = std::max(top, b.value);
  EXPECT_EQ(best.value, top) << "the overall best is the best period's";
}

// The comb's maximum over periods climbing to the window's edge is not its peak (the composed
// Perfume dance at 150 BPM, seed 10, on the hand-set grid: the comb rose from its peak at 149.7 BPM
// to the window's edge at 152.2, towards a grid 2.4 % fast; docs/tempo.md, "The octave and the
// comb on composed dances").
TEST(comb_peak, the_edge_is_no_peak_the_interior_peak_is) {
  std::vector<double> v;
  for (int i = 0; i <= 300; ++i) {  // a peak of 1.0 at 100, a dip at 180, rising to 1.05 at the end
    const double x = i;
    v.push_back(1.0 - 0.001 * std::abs(x - 100.0) * (x < 180.0 ? 1.0 : 0.0) +
                (x >= 180.0 ? -0.08 + 0.13 * (x - 180.0) / 120.0 : 0.0));
  }
  ASSERT_GT(v.back(), v[100]);
  EXPECT_EQ(detail::comb_peak(v, 37), 100u);
  // Jagged bumps on the slope to the edge are no peak within the reach either.
  for (int i = 200; i < 300; i += 3) v[static_cast<std::size_t>(i)] += 0.004;
  EXPECT_EQ(detail::comb_peak(v, 37), 100u);
  // An interior maximum is its own peak: the comb's maximum as before.
  std::vector<double> hill(301);
  for (std::size_t i = 0; i < hill.size(); ++i) hill[i] = -std::abs(static_cast<double>(i) - 140.0);
  EXPECT_EQ(detail::comb_peak(hill, 37), 140u);
  // A window shorter than the reach on both sides: its maximum, wherever it is.
  const std::vector<double> shortw = {0.1, 0.2, 0.3, 0.4};
  EXPECT_EQ(detail::comb_peak(shortw, 37), 3u);
  // No value has its whole reach above the others (a monotone rise): the maximum, at the edge.
  std::vector<double> rise(200);
  for (std::size_t i = 0; i < rise.size(); ++i) rise[i] = static_cast<double>(i);
  EXPECT_EQ(detail::comb_peak(rise, 37), 199u);
}

}  // namespace
}  // namespace dancecut
