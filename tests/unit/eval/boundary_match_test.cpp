#include "dancecut/eval/boundary_match.h"

#include <vector>

#include <gtest/gtest.h>

namespace dancecut {
namespace {

TEST(boundary_match, exact_hits_and_misses) {
  const std::vector<double> ref = {8, 12, 16, 24};
  const std::vector<double> est = {8, 13, 16, 20};
  const detection_score s = score_detection(ref, est, 0.0);
  EXPECT_EQ(s.hits, 2u);
  EXPECT_DOUBLE_EQ(s.precision, 0.5);
  EXPECT_DOUBLE_EQ(s.recall, 0.5);
  EXPECT_DOUBLE_EQ(s.f1, 0.5);
  // Within +-1 count, 13 now matches 12.
  const detection_score s1 = score_detection(ref, est, 1.0);
  EXPECT_EQ(s1.hits, 3u);
  EXPECT_DOUBLE_EQ(s1.precision, 0.75);
  EXPECT_DOUBLE_EQ(s1.recall, 0.75);
}

TEST(boundary_match, one_to_one) {
  // Two estimates next to one reference: only one may count.
  const std::vector<double> ref = {10};
  const std::vector<double> est = {9, 10, 11};
  const detection_score s = score_detection(ref, est, 1.0);
  EXPECT_EQ(s.hits, 1u);
  EXPECT_DOUBLE_EQ(s.precision, 1.0 / 3.0);
  EXPECT_DOUBLE_EQ(s.recall, 1.0);
  EXPECT_DOUBLE_EQ(s.f1, 0.5);
}

TEST(boundary_match, maximal_not_greedy_by_distance) {
  // Nearest-first pairing would pair ref 2 with est 2.9 (distance 0.9 < 1.0 would pair ref 3 ... )
  // and leave ref 3 alone; the maximum matching pairs 1<->2 ... here: ref {2, 3}, est {1.2, 2.9}
  // with window 1: pairing 2<->2.9 (closest) leaves 3 unmatched and 1.2 unmatched (|3-1.2|>1);
  // the maximum pairs 2<->1.2 and 3<->2.9.
  const std::vector<double> ref = {2.0, 3.0};
  const std::vector<double> est = {1.2, 2.9};
  const auto pairs = match_boundaries(ref, est, 1.0);
  ASSERT_EQ(pairs.size(), 2u);
  EXPECT_EQ(pairs[0], (std::pair<std::size_t, std::size_t>{0, 0}));
  EXPECT_EQ(pairs[1], (std::pair<std::size_t, std::size_t>{1, 1}));
}

TEST(boundary_match, unsorted_inputs_and_indices) {
  const std::vector<double> ref = {30.0, 10.0, 20.0};
  const std::vector<double> est = {20.4, 29.0};
  const auto pairs = match_boundaries(ref, est, 0.5);
  ASSERT_EQ(pairs.size(), 1u);
  EXPECT_EQ(pairs[0].first, 2u);   // ref 20
  EXPECT_EQ(pairs[0].second, 0u);  // est 20.4
}

TEST(boundary_match, window_is_inclusive) {
  const std::vector<double> ref = {1.0};
  const std::vector<double> est = {1.5};
  EXPECT_EQ(score_detection(ref, est, 0.5).hits, 1u);
  EXPECT_EQ(score_detection(ref, est, 0.4999).hits, 0u);
}

TEST(boundary_match, empty_sets_score_zero_like_mir_eval) {
  const std::vector<double> none;
  const std::vector<double> some = {1.0, 2.0};
  const detection_score a = score_detection(none, some, 0.5);
  EXPECT_EQ(a.hits, 0u);
  EXPECT_EQ(a.num_estimated, 2u);
  EXPECT_DOUBLE_EQ(a.f1, 0.0);
  const detection_score b = score_detection(some, none, 0.5);
  EXPECT_DOUBLE_EQ(b.precision, 0.0);
  EXPECT_DOUBLE_EQ(b.recall, 0.0);
}

TEST(boundary_match, f1_formula) {
  const detection_score s = make_detection_score(3, 4, 6);
  EXPECT_DOUBLE_EQ(s.precision, 0.5);
  EXPECT_DOUBLE_EQ(s.recall, 0.75);
  EXPECT_DOUBLE_EQ(s.f1, 2 * 0.5 * 0.75 / 1.25);
}

}  // namespace
}  // namespace dancecut
