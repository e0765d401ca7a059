// select_by_sum's dynamic programme (src/segment/detail/select_max_sum.h) against exhaustive search
// on short random grids: its set keeps the gap between its counts and from every phrase start,
// takes only counts over the threshold, and no other such set has a larger sum.
#include "segment/detail/select_max_sum.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <string>
#include <vector>

#include "dancecut/synth/choreography.h"

namespace dancecut {
namespace {

struct grid_case {
  std::vector<double> scores;
  std::vector<std::size_t> phrase_starts;
  std::size_t gap = 2;
  double threshold = 2.0;

  std::string describe() const {
    std::string s = "gap " + std::to_string(gap) + ", phrase starts";
    for (std::size_t p : phrase_starts) s += " " + std::to_string(p);
    s += ", scores";
    for (double v : scores) s += " " + std::to_string(v);
    return s;
  }
};

// Whether the counts in `mask` form an allowed set, and its summed (score - threshold).
bool allowed(const grid_case& c, std::uint32_t mask, double& sum) {
  sum = 0.0;
  for (std::size_t k = 0; k < c.scores.size(); ++k) {
    if (!(mask >> k & 1u)) continue;
    if (c.scores[k] < c.threshold) return false;
    for (std::size_t p : c.phrase_starts)
      if ((k > p ? k - p : p - k) < c.gap) return false;
    for (std::size_t j = k + 1; j < c.scores.size() && j < k + c.gap; ++j)
      if (mask >> j & 1u) return false;
    sum += c.scores[k] - c.threshold;
  }
  return true;
}

double exhaustive_best(const grid_case& c) {
  double best = 0.0;
  for (std::uint32_t mask = 0; mask < (1u << c.scores.size()); ++mask) {
    double sum = 0.0;
    if (allowed(c, mask, sum) && sum > best) best = sum;
  }
  return best;
}

void expect_optimal(const grid_case& c) {
  const std::vector<std::uint8_t> chosen =
      detail::select_max_sum(c.scores, c.phrase_starts, c.gap, c.threshold);
  ASSERT_EQ(chosen.size(), c.scores.size()) << c.describe();
  std::uint32_t mask = 0;
  for (std::size_t k = 0; k < chosen.size(); ++k) {
    if (!chosen[k]) continue;
    mask |= 1u << k;
    EXPECT_GT(c.scores[k], c.threshold) << "count " << k << " adds nothing, " << c.describe();
  }
  double sum = 0.0;
  EXPECT_TRUE(allowed(c, mask, sum)) << "mask " << mask << ", " << c.describe();
  EXPECT_NEAR(sum, exhaustive_best(c), 1e-9) << c.describe();
}

TEST(select_max_sum, matches_exhaustive_search_on_short_random_grids) {
  synth_rng rng(20261224);
  std::size_t with_close_starts = 0, cases = 0;
  for (int i = 0; i < 3000; ++i) {
    grid_case c;
    const int K = 1 + rng.below(16);
    c.gap = static_cast<std::size_t>(1 + rng.below(5));
    c.threshold = rng.uniform() < 0.5 ? 2.0 : -0.5;
    for (int k = 0; k < K; ++k) {
      // Scores around the threshold, a few exactly on it (a gain of 0).
      c.scores.push_back(rng.uniform() < 0.1 ? c.threshold : c.threshold - 2.0 + 4.0 * rng.uniform());
      if (rng.uniform() < 0.2) c.phrase_starts.push_back(static_cast<std::size_t>(k));
    }
    for (std::size_t j = 1; j < c.phrase_starts.size(); ++j)
      if (c.phrase_starts[j] - c.phrase_starts[j - 1] < c.gap) {
        ++with_close_starts;
        break;
      }
    expect_optimal(c);
    ++cases;
    if (HasFailure()) break;
  }
  // The grids the fix of c515dd3 was for: phrase starts closer than the gap.
  EXPECT_GE(with_close_starts, cases / 10);
}

TEST(select_max_sum, leaves_the_phrase_starts_and_their_gap_out) {
  // Phrase starts 0, 8 and 9 (a phrase shift), gap 2: counts 1 and 7-10 are never chosen, however
  // high; of counts 2-4 the programme takes 2 and 4 (sum 2) over 3 alone (1.5), and 12 (0.5).
  grid_case c;
  c.scores = {0, 9, 3, 3.5, 3, 0, 0, 9, 9, 9, 9, 0, 2.5};
  c.phrase_starts = {0, 8, 9};
  c.gap = 2;
  c.threshold = 2.0;
  const std::vector<std::uint8_t> chosen =
      detail::select_max_sum(c.scores, c.phrase_starts, c.gap, c.threshold);
  EXPECT_EQ(chosen, (std::vector<std::uint8_t>{0, 0, 1, 0, 1, 0, 0, 0, 0, 0, 0, 0, 1}));
  expect_optimal(c);
  EXPECT_TRUE(detail::select_max_sum({}, c.phrase_starts, 2, 2.0).empty());
}

}  // namespace
}  // namespace dancecut
