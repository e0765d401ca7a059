// Symmetric and asymmetric arm states (symmetry.h): the threshold, and the cleaning of short runs (a lone
// glitch, runs of exactly alpha frames, shortest first, alternating noise, edges) and the switches.
#include "dancecut/features/symmetry.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

namespace dancecut {
namespace {

using u8s = std::vector<std::uint8_t>;

TEST(symmetry, states_compare_the_difference_with_the_threshold) {
  const std::vector<double> l = {90, 90, 90, 120, 150};
  const std::vector<double> r = {90, 100, 119.9, 90, 90};
  u8s out(5);
  symmetry_states(l, r, 30.0, out);
  EXPECT_EQ(out, (u8s{1, 1, 1, 0, 0}));
}

u8s runs(std::initializer_list<std::pair<int, int>> spec) {
  u8s v;
  for (auto [state, len] : spec)
    v.insert(v.end(), static_cast<std::size_t>(len), static_cast<std::uint8_t>(state));
  return v;
}

TEST(symmetry, a_lone_glitch_takes_the_state_around_it) {
  const u8s in = runs({{1, 10}, {0, 2}, {1, 10}});
  u8s out(in.size());
  clean_short_runs(in, 7, out);
  EXPECT_EQ(out, runs({{1, 22}}));
}

TEST(symmetry, runs_of_exactly_alpha_frames_are_kept) {
  const u8s in = runs({{1, 7}, {0, 7}, {1, 7}});
  u8s out(in.size());
  clean_short_runs(in, 7, out);
  EXPECT_EQ(out, in);
  clean_short_runs(in, 8, out);  // now all three are short: the earliest shortest flips first
  EXPECT_EQ(out, runs({{0, 21}}));
}

TEST(symmetry, shortest_run_is_cleaned_first) {
  // B3 and A2 are both short; A2 (shorter) flips first and joins B3 and B10, so B3 survives as
  // part of a long run. A left-to-right pass would have flipped B3 first instead.
  const u8s in = runs({{1, 10}, {0, 3}, {1, 2}, {0, 10}});
  u8s out(in.size());
  clean_short_runs(in, 4, out);
  EXPECT_EQ(out, runs({{1, 10}, {0, 15}}));
}

TEST(symmetry, alternating_noise_is_absorbed_and_edges_are_cleaned) {
  const u8s in = runs({{0, 2}, {1, 12}, {0, 1}, {1, 1}, {0, 1}, {1, 1}, {0, 12}});
  u8s out(in.size());
  clean_short_runs(in, 7, out);
  const auto sw = state_switches(out);
  ASSERT_EQ(sw.size(), 1u);
  EXPECT_EQ(out.front(), 1);  // the short leading run took the state after it
  EXPECT_EQ(out.back(), 0);
  EXPECT_GE(sw[0], 14u);
  EXPECT_LE(sw[0], 18u);
}

TEST(symmetry, in_place_and_switches) {
  u8s v = runs({{0, 8}, {1, 8}, {0, 8}});
  clean_short_runs(v, 7, v);
  EXPECT_EQ(state_switches(v), (std::vector<std::size_t>{8, 16}));
  EXPECT_TRUE(state_switches(u8s{}).empty());
}

}  // namespace
}  // namespace dancecut
