// Several annotators (eval/annotators.h): merging list truths into the annotator form, and their
// agreement, checked against an example computed by hand.
#include "dancecut/eval/annotators.h"

#include <gtest/gtest.h>

#include <cmath>

namespace dancecut {
namespace {

truth_file list(const std::string& text, const std::string& name) {
  auto t = parse_truth(text, name);
  EXPECT_TRUE(t) << (t ? "" : t.error().describe());
  return *t;
}

// 8 counts at 120 BPM from 1 s.
std::vector<double> grid8() {
  std::vector<double> g;
  for (int k = 0; k < 8; ++k) g.push_back(1.0 + 0.5 * k);
  return g;
}

TEST(annotators, merge_gives_one_column_per_annotator_named_by_the_header) {
  const std::vector<truth_file> files = {
      list("# annotator: ann\n2\n4\n", "a.txt"),
      list("# annotator: bob\n# content_hash: fnv1a64:1\n2\n3.5s\n", "b.txt"), list("2\n4\n6\n", "c.txt")};
  auto m = merge_annotators(files, grid8());
  ASSERT_TRUE(m) << m.error().describe();
  EXPECT_TRUE(m->annotated);
  EXPECT_EQ(m->annotators, (std::vector<std::string>{"ann", "bob", "c.txt"}));
  EXPECT_EQ(m->content_hash, "fnv1a64:1");
  ASSERT_EQ(m->row_counts.size(), 8u);
  EXPECT_EQ(m->votes[5], (std::vector<std::uint8_t>{0, 1, 0})) << "3.5 s is count 5";
  EXPECT_EQ(m->votes[2], (std::vector<std::uint8_t>{1, 1, 1}));
  EXPECT_EQ(m->boundaries(truth_level::all).size(), 1u);
  EXPECT_EQ(m->boundaries(truth_level::majority).size(), 2u);  // counts 2 and 4
  EXPECT_EQ(m->boundaries(truth_level::any).size(), 4u);       // 2, 4, 5, 6
}

TEST(annotators, merge_refuses_one_annotator_and_two_takes) {
  const std::vector<truth_file> one = {list("2\n", "a.txt")};
  auto m1 = merge_annotators(one, grid8());
  ASSERT_FALSE(m1);
  EXPECT_EQ(m1.error().code, error_code::usage);
  const std::vector<truth_file> two_takes = {list("# content_hash: fnv1a64:1\n2\n", "a.txt"),
                                             list("# content_hash: fnv1a64:2\n2\n", "b.txt")};
  auto m2 = merge_annotators(two_takes, grid8());
  ASSERT_FALSE(m2);
  EXPECT_EQ(m2.error().code, error_code::value);
  EXPECT_EQ(m2.error().file, "b.txt");
}

// By hand, 3 annotators over counts 0..7: ann {2, 4}, bob {2, 5}, c {2, 4, 6}.
// Marks per count: 0 0 3 0 2 1 1 0. P_i = (y^2 + (3 - y)^2 - 3) / 6: 1 for y = 0 or 3, 1/3 for y = 1
// or 2, so P = (5 * 1 + 3 * 1/3) / 8 = 0.75. p(mark) = 7 / 24, Pe = (7/24)^2 + (17/24)^2 = 338/576.
// kappa = (0.75 - 338/576) / (1 - 338/576) = (432 - 338) / (576 - 338) = 94 / 238 = 0.39496.
// Pairwise F1: ann/bob 2*1/4 = 0.5, ann/c 2*2/5 = 0.8, bob/c 2*1/5 = 0.4; mean 1.7/3.
TEST(annotators, agreement_matches_the_hand_computed_example) {
  const std::vector<truth_file> files = {list("# annotator: ann\n2\n4\n", "a.txt"),
                                         list("# annotator: bob\n2\n5\n", "b.txt"),
                                         list("2\n4\n6\n", "c.txt")};
  auto m = merge_annotators(files, grid8());
  ASSERT_TRUE(m);
  const annotator_agreement ag = measure_agreement(*m, 0, 7);
  EXPECT_EQ(ag.counts, 8u);
  EXPECT_NEAR(ag.observed, 0.75, 1e-12);
  EXPECT_NEAR(ag.expected, 338.0 / 576.0, 1e-12);
  EXPECT_NEAR(ag.fleiss_kappa, 94.0 / 238.0, 1e-12);
  ASSERT_EQ(ag.pairs.size(), 3u);
  EXPECT_NEAR(ag.pairs[0].f1, 0.5, 1e-12);
  EXPECT_NEAR(ag.pairs[1].f1, 0.8, 1e-12);
  EXPECT_NEAR(ag.pairs[2].f1, 0.4, 1e-12);
  EXPECT_EQ(ag.pairs[1].both, 2u);
  EXPECT_NEAR(ag.mean_pairwise_f1, 1.7 / 3.0, 1e-12);
  // The trimmed range (counts 1..6) leaves out two unmarked counts: P = 4/6, p(mark) = 7/18.
  const annotator_agreement t = measure_agreement(*m, 1, 6);
  EXPECT_EQ(t.counts, 6u);
  const double pe = (7.0 / 18.0) * (7.0 / 18.0) + (11.0 / 18.0) * (11.0 / 18.0);
  EXPECT_NEAR(t.fleiss_kappa, (4.0 / 6.0 - pe) / (1.0 - pe), 1e-12);
}

TEST(annotators, perfect_and_undefined_agreement) {
  const std::vector<truth_file> same = {list("2\n4\n", "a.txt"), list("2\n4\n", "b.txt")};
  const annotator_agreement ag = measure_agreement(*merge_annotators(same, grid8()), 0, 7);
  EXPECT_NEAR(ag.fleiss_kappa, 1.0, 1e-12);
  EXPECT_NEAR(ag.mean_pairwise_f1, 1.0, 1e-12);
  // Nobody marks anything in range: every count rated alike, kappa undefined.
  const annotator_agreement none = measure_agreement(*merge_annotators(same, grid8()), 5, 7);
  EXPECT_TRUE(std::isnan(none.fleiss_kappa));
  EXPECT_NEAR(none.mean_pairwise_f1, 1.0, 1e-12);
}

TEST(truth_header, annotator_and_content_hash_are_read_from_comments) {
  const truth_file t =
      list("# dancecut truth\n# annotator: Mika S\n# content_hash: fnv1a64:00ff\n8  # 2.1\n", "m.txt");
  EXPECT_EQ(t.annotator, "Mika S");
  EXPECT_EQ(t.content_hash, "fnv1a64:00ff");
  ASSERT_EQ(t.entries.size(), 1u);
  EXPECT_EQ(t.entries[0].count, 8);
}

}  // namespace
}  // namespace dancecut
