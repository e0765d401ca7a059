#include "dancecut/eval/evaluate.h"

#include <vector>

#include <gtest/gtest.h>

namespace dancecut {
namespace {

// 120 BPM from 2 s: count k at 2 + 0.5 k, counts 0..32.
std::vector<double> grid() {
  std::vector<double> g;
  for (int k = 0; k <= 32; ++k) g.push_back(2.0 + 0.5 * k);
  return g;
}

std::vector<boundary_point> on_grid(const std::vector<std::int64_t>& counts) {
  std::vector<boundary_point> v;
  for (auto c : counts) v.push_back({c, 2.0 + 0.5 * static_cast<double>(c)});
  return v;
}

const tolerance_result& find(const boundary_evaluation& e, const std::string& name) {
  for (const auto& r : e.results) {
    if (r.name == name) return r;
  }
  ADD_FAILURE() << "no result " << name;
  return e.results.front();
}

TEST(evaluate, hand_made_case_all_tolerances) {
  // Truth 0, 8, 12, 16, 22, 24, 32; prediction 0, 8, 13, 16, 20, 24, 28, 32.
  // Counts 0 and 32 are the grid ends and are left out of both.
  const auto truth = on_grid({0, 8, 12, 16, 22, 24, 32});
  const auto pred = on_grid({0, 8, 13, 16, 20, 24, 28, 32});
  const boundary_evaluation e = evaluate_boundaries(truth, pred, 0, 32);
  ASSERT_EQ(e.truth.size(), 5u);
  ASSERT_EQ(e.predicted.size(), 6u);
  ASSERT_EQ(e.results.size(), 4u);
  // exact: 8, 16, 24 -> P 3/6, R 3/5
  const auto& ex = find(e, "count_exact");
  EXPECT_EQ(ex.score.hits, 3u);
  EXPECT_DOUBLE_EQ(ex.score.precision, 0.5);
  EXPECT_DOUBLE_EQ(ex.score.recall, 0.6);
  EXPECT_NEAR(ex.score.f1, 2 * 0.5 * 0.6 / 1.1, 1e-12);
  // +-1: also 13<->12 -> 4 hits
  const auto& pm1 = find(e, "count_pm1");
  EXPECT_EQ(pm1.score.hits, 4u);
  // 0.5 s = 1 count at 120 BPM: same as +-1
  EXPECT_EQ(find(e, "time_0.5s").score.hits, 4u);
  // 3 s = 6 counts: 20<->22 too, 28 has no truth left within 6 counts (24 taken)... 28<->22? 22 is
  // taken by 20; so 5 hits: 8,12/13,16,22/20,24 ; 28 unmatched
  const auto& t3 = find(e, "time_3s");
  EXPECT_EQ(t3.score.hits, 5u);
  EXPECT_DOUBLE_EQ(t3.score.recall, 1.0);
  EXPECT_DOUBLE_EQ(t3.score.precision, 5.0 / 6.0);
  EXPECT_EQ(e.missed, (std::vector<std::int64_t>{12, 22}));
  EXPECT_EQ(e.extra, (std::vector<std::int64_t>{13, 20, 28}));
}

TEST(evaluate, no_trim_keeps_ends) {
  const auto truth = on_grid({0, 8, 32});
  const auto pred = on_grid({0, 32});
  eval_tolerances tol;
  tol.trim_ends = false;
  const boundary_evaluation e = evaluate_boundaries(truth, pred, 0, 32, tol);
  EXPECT_EQ(e.results[0].score.hits, 2u);
  EXPECT_DOUBLE_EQ(e.results[0].score.precision, 1.0);
  EXPECT_NEAR(e.results[0].score.recall, 2.0 / 3.0, 1e-12);
  const boundary_evaluation trimmed = evaluate_boundaries(truth, pred, 0, 32);
  EXPECT_EQ(trimmed.predicted.size(), 0u);
  EXPECT_DOUBLE_EQ(trimmed.results[0].score.f1, 0.0);
}

TEST(evaluate, time_matching_uses_times_not_counts) {
  // A predicted boundary on count 9 but with its own time close to count 8.
  std::vector<boundary_point> truth = on_grid({8});
  std::vector<boundary_point> pred = {{9, 6.1}};
  const boundary_evaluation e = evaluate_boundaries(truth, pred, 0, 32);
  EXPECT_EQ(find(e, "count_exact").score.hits, 0u);
  EXPECT_EQ(find(e, "time_0.5s").score.hits, 1u);  // |6.1 - 6.0| <= 0.5
}

TEST(evaluate, resolve_truth_on_grid) {
  const auto g = grid();
  std::vector<truth_entry> entries(3);
  entries[0].count = 8;
  entries[1].time_s = 8.2;  // nearest count: (8.2 - 2) / 0.5 = 12.4 -> 12
  entries[2].time_s = 8.25; // exactly between 12 and 13: the later count
  const auto r = resolve_truth(entries, g, "t.txt");
  ASSERT_TRUE(r) << r.error().describe();
  ASSERT_EQ(r->size(), 3u);
  EXPECT_EQ((*r)[0].count, 8);
  EXPECT_DOUBLE_EQ((*r)[0].time_s, 6.0);
  EXPECT_EQ((*r)[1].count, 12);
  EXPECT_DOUBLE_EQ((*r)[1].time_s, 8.2);
  EXPECT_EQ((*r)[2].count, 13);
}

TEST(evaluate, resolve_truth_errors_name_line) {
  const auto g = grid();
  std::vector<truth_entry> entries(1);
  entries[0].count = 40;
  entries[0].line = 7;
  auto r = resolve_truth(entries, g, "t.txt");
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().code, error_code::range);
  EXPECT_EQ(r.error().line, 7);
  EXPECT_NE(r.error().message.find("last count 32"), std::string::npos);
  entries[0].count = -1;
  entries[0].time_s = 40.0;
  r = resolve_truth(entries, g, "t.txt");
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().describe().find("t.txt:7"), std::string::npos);
}

TEST(evaluate, nearest_count) {
  const auto g = grid();
  EXPECT_EQ(nearest_count(g, 0.0), 0);
  EXPECT_EQ(nearest_count(g, 100.0), 32);
  EXPECT_EQ(nearest_count(g, 2.74), 1);
  EXPECT_EQ(nearest_count(g, 2.76), 2);
}

TEST(evaluate, names) {
  EXPECT_EQ(count_tolerance_name(0), "count_exact");
  EXPECT_EQ(count_tolerance_name(1), "count_pm1");
  EXPECT_EQ(time_window_name(0.5), "time_0.5s");
  EXPECT_EQ(time_window_name(3.0), "time_3s");
}

}  // namespace
}  // namespace dancecut
