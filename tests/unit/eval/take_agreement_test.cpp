// Agreement across takes (eval/take_agreement.h), on small examples worked out by hand.
#include "dancecut/eval/take_agreement.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace dancecut {
namespace {

take_agreement_options counts_1_to(std::int64_t last, bool skip_phrase_starts = true) {
  take_agreement_options o;
  o.first_count = 1;
  o.last_count = last;
  if (skip_phrase_starts)
    for (std::int64_t c = 0; c <= last; c += 8) o.left_out.push_back(c);
  return o;
}

TEST(take_agreement, pairwise_f1_exact_and_within_one_count) {
  // Inside the phrases of counts 1..23 (8 and 16 left out): A {2, 6, 12}, B {2, 7, 12, 20}.
  // Exact: 2 common of 3 and 4 -> F1 4/7. Within one count: 6~7 also pairs -> 3 of 3 and 4 -> 6/7.
  const std::vector<take_boundaries> takes = {{"A", {0, 2, 6, 8, 12, 16}, {}, {}},
                                              {"B", {0, 2, 7, 8, 12, 16, 20}, {}, {}}};
  auto r = measure_take_agreement(takes, counts_1_to(23));
  ASSERT_TRUE(r) << r.error().describe();
  EXPECT_EQ(r->counts, 21u);
  EXPECT_EQ(r->boundaries, (std::vector<std::size_t>{3, 4}));
  ASSERT_EQ(r->pairs.size(), 1u);
  EXPECT_NEAR(r->pairs[0].f1_exact, 4.0 / 7.0, 1e-12);
  EXPECT_NEAR(r->pairs[0].f1_pm1, 6.0 / 7.0, 1e-12);
  EXPECT_EQ(r->pairs[0].exact.hits, 2u);
  EXPECT_EQ(r->pairs[0].pm1.hits, 3u);
  EXPECT_NEAR(r->mean_f1_exact, 4.0 / 7.0, 1e-12);
  EXPECT_EQ(r->agreed, (std::vector<std::int64_t>{2, 12}));
  // Disputed: 6 (A, B one later), 7 (B, A one earlier), 20 (B alone).
  ASSERT_EQ(r->disagreements.size(), 3u);
  EXPECT_EQ(r->disagreements[0].count, 6);
  EXPECT_TRUE(r->disagreements[0].takes[0].marked);
  EXPECT_TRUE(r->disagreements[0].takes[1].neighbour);
  EXPECT_EQ(r->disagreements[2].count, 20);
  EXPECT_FALSE(r->disagreements[2].takes[0].neighbour);
  EXPECT_TRUE(std::isnan(r->disagreements[2].takes[0].score)) << "no scores were given";

  // With the phrase starts scored, both takes share them: exact 4 of 5 and 6 -> 8/11.
  auto all = measure_take_agreement(takes, counts_1_to(23, false));
  ASSERT_TRUE(all);
  EXPECT_NEAR(all->mean_f1_exact, 8.0 / 11.0, 1e-12);
}

TEST(take_agreement, three_takes_mean_and_kappa) {
  // Counts 1..7 (no phrase start inside): A {2, 5}, B {2, 5}, C {3}.
  // Pairs: A-B 1, A-C 0, B-C 0 -> mean 1/3. Fleiss: per count marks 0,1(2:2),... computed below.
  const std::vector<take_boundaries> takes = {
      {"A", {2, 5}, {}, {}}, {"B", {2, 5}, {}, {}}, {"C", {3}, {}, {}}};
  auto r = measure_take_agreement(takes, counts_1_to(7));
  ASSERT_TRUE(r) << r.error().describe();
  ASSERT_EQ(r->pairs.size(), 3u);
  EXPECT_NEAR(r->mean_f1_exact, 1.0 / 3.0, 1e-12);
  // Within one count C's 3 pairs with 2: A-C and B-C 2 * 1 / (2 + 1) = 2/3 -> mean (1 + 4/3) / 3.
  EXPECT_NEAR(r->mean_f1_pm1, (1.0 + 4.0 / 3.0) / 3.0, 1e-12);
  // 7 counts, marks per count {1:0, 2:2, 3:1, 4:0, 5:2, 6:0, 7:0}. Per-count agreement P_i =
  // (m(m-1) + (3-m)(2-m)) / 6: 1, 1/3, 1/3, 1, 1/3, 1, 1 -> P = 5/7. Shares: 5/21 marked ->
  // Pe = (5/21)^2 + (16/21)^2 = 281/441. kappa = (5/7 - 281/441) / (1 - 281/441) = 34/160.
  EXPECT_NEAR(r->fleiss_kappa, 34.0 / 160.0, 1e-12);
  ASSERT_EQ(r->disagreements.size(), 3u);  // 2, 3, 5
  EXPECT_EQ(r->disagreements[1].count, 3);
  EXPECT_EQ(r->disagreements[1].marked, 1u);
  EXPECT_TRUE(r->disagreements[1].takes[0].neighbour);
}

TEST(take_agreement, carries_each_takes_cue_values_at_a_disputed_count) {
  std::vector<double> sa(10, 0.0), sb(10, 0.0);
  std::vector<std::uint32_t> ca(10, 0), cb(10, 0);
  sa[4] = 2.0, ca[4] = 1u << 4;
  sb[4] = 1.2, cb[4] = 1u << 5;
  const std::vector<take_boundaries> takes = {{"A", {4}, sa, ca}, {"B", {}, sb, cb}};
  auto r = measure_take_agreement(takes, counts_1_to(7));
  ASSERT_TRUE(r);
  ASSERT_EQ(r->disagreements.size(), 1u);
  EXPECT_EQ(r->disagreements[0].takes[0].score, 2.0);
  EXPECT_EQ(r->disagreements[0].takes[1].score, 1.2);
  EXPECT_EQ(r->disagreements[0].takes[1].cues, 1u << 5);
  EXPECT_EQ(r->mean_f1_exact, 0.0);
}

TEST(take_agreement, refuses_one_take_no_counts_and_short_cue_values) {
  const std::vector<take_boundaries> one = {{"A", {2}, {}, {}}};
  EXPECT_EQ(measure_take_agreement(one, counts_1_to(7)).error().code, error_code::usage);
  const std::vector<take_boundaries> two = {{"A", {2}, {}, {}}, {"B", {2}, {1.0, 2.0}, {}}};
  EXPECT_EQ(measure_take_agreement(two, counts_1_to(0)).error().code, error_code::usage);
  EXPECT_EQ(measure_take_agreement(two, counts_1_to(7)).error().code, error_code::range);
}

}  // namespace
}  // namespace dancecut
