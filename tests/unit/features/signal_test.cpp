// The signal kernels (signal.h): Gaussian smoothing keeps constants and spreads an impulse symmetrically, the
// derivative of a line, local minima with a window and plateaus, percentiles that interpolate and skip NaN.
#include "dancecut/features/signal.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace dancecut {
namespace {

TEST(signal, gaussian_keeps_constants_and_spreads_an_impulse_symmetrically) {
  std::vector<double> c(50, 3.0), out(50);
  gaussian_smooth(c, 4.0, out);
  for (double v : out) EXPECT_NEAR(v, 3.0, 1e-12);
  std::vector<double> imp(41, 0.0);
  imp[20] = 1.0;
  std::vector<double> o2(41);
  gaussian_smooth(imp, 2.0, o2);
  EXPECT_NEAR(o2[18], o2[22], 1e-15);
  EXPECT_GT(o2[20], o2[19]);
  double sum = 0;
  for (double v : o2) sum += v;
  EXPECT_NEAR(sum, 1.0, 1e-3);
}

TEST(signal, derivative_of_a_line) {
  std::vector<double> x = {0, 2, 4, 6}, d(4);
  derivative(x, 0.5, d);
  for (double v : d) EXPECT_NEAR(v, 4.0, 1e-12);
}

TEST(signal, local_minima_window_and_plateaus) {
  const std::vector<double> x = {5, 4, 3, 4, 5, 1, 5, 5, 2, 2, 5};
  EXPECT_EQ(local_minima(x, 1), (std::vector<std::size_t>{2, 5, 8}));
  EXPECT_EQ(local_minima(x, 3), (std::vector<std::size_t>{5}));  // 8 is within 3 of the deeper 5
  EXPECT_TRUE(local_minima(std::vector<double>(10, 1.0), 2).empty());
}

TEST(signal, percentile_interpolates_and_skips_nan) {
  const std::vector<double> x = {4, 1, std::nan(""), 3, 2};
  EXPECT_DOUBLE_EQ(percentile(x, 0), 1.0);
  EXPECT_DOUBLE_EQ(percentile(x, 100), 4.0);
  EXPECT_DOUBLE_EQ(percentile(x, 50), 2.5);
  EXPECT_TRUE(std::isnan(percentile(std::vector<double>{}, 50)));
}

}  // namespace
}  // namespace dancecut
