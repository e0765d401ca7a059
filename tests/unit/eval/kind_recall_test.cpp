// Recall by the kind of change (kind_recall.h): only unit starts inside phrases count (a phrase
// start is rule 1's), a boundary with several kinds counts under each, hits are exact or within
// one count, "all" comes first and the kinds in order of first appearance, and tallies add up.
#include "dancecut/eval/kind_recall.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace dancecut {
namespace {

const kind_recall& find(const std::vector<kind_recall>& r, const std::string& kind) {
  for (const kind_recall& k : r)
    if (k.kind == kind) return k;
  static const kind_recall none;
  ADD_FAILURE() << "no kind " << kind;
  return none;
}

TEST(split_changes, kinds_without_none_or_blanks) {
  EXPECT_EQ(split_changes("figure,feet"), (std::vector<std::string>{"figure", "feet"}));
  EXPECT_EQ(split_changes("level"), (std::vector<std::string>{"level"}));
  EXPECT_TRUE(split_changes("none").empty());
  EXPECT_TRUE(split_changes("").empty());
}

TEST(recall_by_kind, counts_inner_unit_starts_by_kind) {
  const std::vector<labelled_boundary> truth = {
      {0, "none"},          // a phrase start: not counted
      {4, "feet"},          // found exactly
      {8, "figure"},        // a phrase start: not counted
      {12, "figure,feet"},  // found one count early: within one count only
      {14, "level"},        // missed
      {20, "feet"},         // found exactly
  };
  const std::vector<std::int64_t> predicted = {20, 0, 4, 8, 11, 30};  // unsorted, with extras
  const std::vector<kind_recall> r = recall_by_kind(truth, predicted);
  ASSERT_FALSE(r.empty());
  EXPECT_EQ(r[0].kind, "all");
  EXPECT_EQ(r[0].truth, 4u);
  EXPECT_EQ(r[0].hits, 2u);
  EXPECT_EQ(r[0].hits_pm1, 3u);
  EXPECT_DOUBLE_EQ(r[0].recall(), 0.5);
  EXPECT_DOUBLE_EQ(r[0].recall_pm1(), 0.75);
  // The kinds in order of first appearance among the inner starts: feet, figure, level.
  ASSERT_EQ(r.size(), 4u);
  EXPECT_EQ(r[1].kind, "feet");
  EXPECT_EQ(r[2].kind, "figure");
  EXPECT_EQ(r[3].kind, "level");
  EXPECT_EQ(find(r, "feet").truth, 3u);
  EXPECT_EQ(find(r, "feet").hits, 2u);
  EXPECT_EQ(find(r, "feet").hits_pm1, 3u);
  EXPECT_EQ(find(r, "figure").truth, 1u);  // the phrase start at 8 does not count
  EXPECT_EQ(find(r, "figure").hits, 0u);
  EXPECT_EQ(find(r, "level").hits_pm1, 0u);
  EXPECT_DOUBLE_EQ(kind_recall{}.recall(), 0.0);
}

TEST(recall_by_kind, phrase_length_and_offset_move_the_phrase_starts) {
  const std::vector<labelled_boundary> truth = {{2, "feet"}, {4, "feet"}, {6, "feet"}};
  const std::vector<std::int64_t> none;
  // 4-count phrases from count 2: 2 and 6 are phrase starts, 4 is inside.
  const std::vector<kind_recall> r = recall_by_kind(truth, none, 4, 2);
  EXPECT_EQ(find(r, "all").truth, 1u);
  EXPECT_EQ(find(r, "feet").truth, 1u);
}

TEST(accumulate, adds_tallies_and_appends_new_kinds) {
  std::vector<kind_recall> a = {{"all", 4, 2, 3}, {"feet", 3, 2, 3}};
  const std::vector<kind_recall> b = {{"all", 2, 1, 1}, {"turn", 2, 1, 1}};
  accumulate(a, b);
  ASSERT_EQ(a.size(), 3u);
  EXPECT_EQ(find(a, "all").truth, 6u);
  EXPECT_EQ(find(a, "all").hits, 3u);
  EXPECT_EQ(find(a, "feet").truth, 3u);
  EXPECT_EQ(find(a, "turn").hits_pm1, 1u);
}

}  // namespace
}  // namespace dancecut
