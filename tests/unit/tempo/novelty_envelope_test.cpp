// Novelty envelopes (novelty_envelope.h): sample times and duration; resampling keeps a linear
// signal and its span; the high-pass, rectify and normalise step removes the local mean, leaves
// no negative value and unit standard deviation (a constant stays zero); sums weight and pad.
#include "dancecut/tempo/novelty_envelope.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numeric>
#include <vector>

namespace dancecut {
namespace {

novelty_envelope ramp(double rate, std::size_t n, double start) {
  novelty_envelope e;
  e.rate_hz = rate;
  e.start_s = start;
  for (std::size_t i = 0; i < n; ++i) e.values.push_back(2.0 * e.time_of(i));
  return e;
}

TEST(novelty_envelope, sample_times_and_duration) {
  const novelty_envelope e = ramp(100.0, 201, 0.5);
  EXPECT_DOUBLE_EQ(e.time_of(0), 0.5);
  EXPECT_NEAR(e.time_of(100), 1.5, 1e-12);
  EXPECT_NEAR(e.duration_s(), 2.0, 1e-12);
  novelty_envelope one;
  one.rate_hz = 100.0;
  one.values = {1.0};
  EXPECT_EQ(one.duration_s(), 0.0);
}

TEST(resample_envelope, keeps_a_linear_signal_and_its_span) {
  const novelty_envelope e = ramp(120.0, 241, 0.25);
  const novelty_envelope r = resample_envelope(e, 50.0);
  EXPECT_DOUBLE_EQ(r.rate_hz, 50.0);
  EXPECT_DOUBLE_EQ(r.start_s, e.start_s);
  EXPECT_NEAR(r.duration_s(), e.duration_s(), 1.0 / 50.0);
  for (std::size_t i = 0; i < r.values.size(); ++i) EXPECT_NEAR(r.values[i], 2.0 * r.time_of(i), 1e-9) << i;
}

TEST(highpass_rectify_normalise, removes_the_local_mean_rectifies_and_scales) {
  const double rate = 100.0;
  std::vector<double> v;
  for (int i = 0; i < 2000; ++i) v.push_back(5.0 + 0.01 * i + std::sin(2.0 * M_PI * 2.0 * i / rate));
  highpass_rectify_normalise(v, rate, 1.0);
  double sum = 0.0, sq = 0.0;
  for (double x : v) {
    EXPECT_GE(x, 0.0);
    sum += x;
    sq += x * x;
  }
  const double n = static_cast<double>(v.size());
  EXPECT_NEAR(std::sqrt(sq / n - (sum / n) * (sum / n)), 1.0, 1e-6);
  // The 2 Hz wave survives the 1 s moving average: the positive half-waves, 2 per second.
  int peaks = 0;
  for (std::size_t i = 200; i + 1 < 1800; ++i)
    if (v[i] > v[i - 1] && v[i] >= v[i + 1] && v[i] > 0.5) ++peaks;
  EXPECT_NEAR(peaks, 32, 1);
  std::vector<double> flat(500, 3.0);
  highpass_rectify_normalise(flat, rate, 1.0);
  for (double x : flat) EXPECT_EQ(x, 0.0);
}

TEST(sum_envelopes, weights_and_zero_pads) {
  novelty_envelope a, b;
  a.rate_hz = b.rate_hz = 100.0;
  a.values = {1.0, 2.0, 3.0};
  b.values = {10.0, 20.0};
  const std::vector<novelty_envelope> parts = {a, b};
  const std::vector<double> w = {2.0, 0.5};
  const novelty_envelope s = sum_envelopes(parts, w, "both");
  EXPECT_EQ(s.name, "both");
  EXPECT_DOUBLE_EQ(s.rate_hz, 100.0);
  EXPECT_EQ(s.values, (std::vector<double>{7.0, 14.0, 6.0}));
  EXPECT_TRUE(sum_envelopes({}, {}, "none").values.empty());
}

}  // namespace
}  // namespace dancecut
