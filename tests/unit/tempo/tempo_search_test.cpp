// The tempi a salience supports (include/dancecut/tempo/tempo_search.h, supported_tempi).
#include "dancecut/tempo/tempo_search.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace dancecut {
namespace {

// A salience over 100-200 BPM (1 BPM grid) with a smaller peak at 120 and a larger one at 161.
struct two_peaks {
  std::vector<double> grid, salience;
  two_peaks() {
    for (int b = 100; b <= 200; ++b) {
      grid.push_back(b);
      const double x = b;
      salience.push_back(0.5 * std::exp(-0.5 * std::pow((x - 120.0) / 3.0, 2)) +
                         std::exp(-0.5 * std::pow((x - 161.0) / 4.0, 2)));
    }
  }
};

TEST(supported_tempi, climbs_to_the_nearest_peak_and_spans_its_top) {
  const two_peaks s;
  const tempo_support up = supported_tempi(s.grid, s.salience, 166.7, 0.9);
  ASSERT_TRUE(up.found);
  EXPECT_NEAR(up.peak_bpm, 161.0, 0.1);
  // exp(-x^2/2) >= 0.9 for |x| <= 0.459: 161 +- 1.84 BPM, on the 1 BPM grid 160..162.
  EXPECT_DOUBLE_EQ(up.low_bpm, 160.0);
  EXPECT_DOUBLE_EQ(up.high_bpm, 162.0);
  EXPECT_LT(up.high_bpm, 166.7);
  // From 125 the climb reaches the smaller peak, not the larger one.
  const tempo_support low = supported_tempi(s.grid, s.salience, 125.0, 0.5);
  ASSERT_TRUE(low.found);
  EXPECT_NEAR(low.peak_bpm, 120.0, 0.1);
  EXPECT_LE(low.low_bpm, 117.0);
  EXPECT_GE(low.high_bpm, 123.0);
}

TEST(supported_tempi, nothing_outside_the_grid_or_without_salience) {
  const two_peaks s;
  EXPECT_FALSE(supported_tempi(s.grid, s.salience, 250.0, 0.9).found);
  const std::vector<double> zero(s.grid.size(), 0.0);
  EXPECT_FALSE(supported_tempi(s.grid, zero, 150.0, 0.9).found);
  EXPECT_FALSE(supported_tempi({}, {}, 150.0, 0.9).found);
}

}  // namespace
}  // namespace dancecut
