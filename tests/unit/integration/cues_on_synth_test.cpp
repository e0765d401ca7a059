// The default `dancecut` method on the wider synthetic vocabulary: every kind of change found
// inside phrases, on held-out seeds (the defaults were chosen on bench/segment/cue_suite.sh's
// `tune` suites, seeds 1001-1212, under a cap on the Perfume takes' boundary count) and on the
// held-out move family wide_b; and precision kept on a steady figure. docs/evaluation.md has the
// tables these floors come from.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "analysed_take.h"
#include "dancecut/eval/synth_suite.h"
#include "dancecut/features/feature_set.h"
#include "dancecut/segment/count_grid.h"
#include "dancecut/segment/segmentation.h"
#include "dancecut/synth/dancer.h"

namespace dancecut {
namespace {

synth_suite suite(move_family f, std::uint64_t first, int n, double jitter, double wobble, double behind) {
  synth_suite s;
  s.family = f;
  for (int i = 0; i < n; ++i) s.seeds.push_back(first + static_cast<std::uint64_t>(i));
  s.jitter_deg = jitter;
  s.wobble_beats = wobble;
  s.behind_beat_s = behind;
  return s;
}

std::string describe(const suite_score& r) {
  std::string out = "P " + std::to_string(r.exact.precision) + " R " + std::to_string(r.exact.recall) +
                    " F1 " + std::to_string(r.exact.f1) + ";";
  for (const kind_recall& k : r.by_kind)
    out += " " + k.kind + " " + std::to_string(k.hits) + "/" + std::to_string(k.truth);
  return out;
}

// Every kind of change is held to kind_floor but the ones given in `weak` (kind, floor); none is
// weak since the arm shape's texture onset (2026-12-24 night: a new arm figure on the held-out
// move family's fresh seeds 0.78-0.83 -> 0.87-0.88); docs/evaluation.md, "Wider vocabulary", "The
// landing pattern" and "The closest figures".
void expect_floors(const synth_suite& s, double kind_floor,
                   const std::vector<std::pair<std::string, double>>& weak, double f1_floor) {
  const result<suite_score> r = score_synth_suite(s, segment_options{});
  ASSERT_TRUE(r) << r.error().describe();
  EXPECT_GE(r->exact.f1, f1_floor) << describe(*r);
  const std::vector<std::string> kinds = {"figure",    "symmetry", "feet",     "level",
                                          "direction", "travel",   "isolation"};
  for (const std::string& kind : kinds) {
    double floor = kind_floor;
    for (const auto& [name, f] : weak)
      if (name == kind) floor = f;
    bool seen = false;
    for (const kind_recall& k : r->by_kind) {
      if (k.kind != kind) continue;
      seen = true;
      EXPECT_GE(k.truth, 3u) << kind << ": too few inner unit starts to score";
      EXPECT_GE(k.recall(), floor) << kind << ": " << describe(*r);
    }
    EXPECT_TRUE(seen) << "no inner unit start changes " << kind << ": " << describe(*r);
  }
}

TEST(cues_on_synth, held_out_seeds_find_every_kind_of_change) {
  // The floors, every kind >= 0.85 and F1 >= 0.92 (measured with the landing pattern,
  // 2026-12-24 evening: F1 0.989, feet 22/23, figure 31/32, isolation 22/23, every other kind 1.0;
  // with the tuning family's swaying forward point and the arm shape's texture onset, 2026-12-24
  // night: the same).
  expect_floors(suite(move_family::wide, 1, 24, 1.0, 0.05, 0.0), 0.85, {}, 0.92);
}

TEST(cues_on_synth, held_out_move_family_finds_every_kind_of_change) {
  // The floors (measured F1 0.967; figure 31/32, every other kind 1.0; 0.958 and figure
  // 28/32 before the arm shape's texture onset; before the landing pattern feet 14/17 and figure
  // 26/32 were held to 0.75).
  expect_floors(suite(move_family::wide_b, 1, 24, 1.0, 0.05, 0.0), 0.85, {}, 0.92);
}

TEST(cues_on_synth, heavy_noise_keeps_f1) {
  for (move_family f : {move_family::wide, move_family::wide_b}) {
    const result<suite_score> r = score_synth_suite(suite(f, 101, 24, 1.5, 0.1, 0.04), segment_options{});
    ASSERT_TRUE(r) << r.error().describe();
    // The floor, 0.85; measured 0.944 (wide) and 0.928 (wide_b) on these 24 seeds (0.959 /
    // 0.932 before the arm shape's texture onset: recall up, precision down).
    EXPECT_GE(r->exact.f1, 0.85) << move_family_name(f) << ": " << describe(*r);
  }
}

// Seeds read once (bench/segment/cue_suite.sh `fresh` and `fresh2`, docs/evaluation.md; never
// tuned on): the F1 floors hold (measured with the arm shape's texture onset, noisy 0.981 / 0.983
// wide, 0.953 / 0.943 wide_b, heavy 0.952 / 0.941 wide, 0.880 / 0.897 wide_b) and every kind
// reaches 0.85 (a new figure on wide_b 21/24 and 20/23, 20/24 and 18/23 before the onset; feet
// 24/26, 18/20, 24/24, 23/23).
TEST(cues_on_synth, fresh_held_out_seeds_keep_f1) {
  for (const auto& [noisy, heavy] : {std::pair<std::uint64_t, std::uint64_t>{201, 301}, {401, 601}}) {
    expect_floors(suite(move_family::wide, noisy, 24, 1.0, 0.05, 0.0), 0.85, {}, 0.92);
    expect_floors(suite(move_family::wide_b, noisy, 24, 1.0, 0.05, 0.0), 0.85, {}, 0.92);
    for (move_family f : {move_family::wide, move_family::wide_b}) {
      const result<suite_score> r = score_synth_suite(suite(f, heavy, 24, 1.5, 0.1, 0.04), segment_options{});
      ASSERT_TRUE(r) << r.error().describe();
      EXPECT_GE(r->exact.f1, 0.85) << move_family_name(f) << " seeds " << heavy << ": " << describe(*r);
    }
  }
}

// A figure that repeats every 2 counts (arm circles, steps on every other count) for four
// phrases cut into 4-count units that change nothing, with noise: no boundary but the phrase starts.
// (The defaults before 2026-12-18 put one at count 18, from the foot novelty, under the threshold 2.)
TEST(cues_on_synth, steady_noisy_figure_is_no_boundary) {
  synth_options o;
  o.bpm = 124.0;
  o.fps = 40.0;
  o.start_s = 1.5;
  o.jitter_deg = 1.0;
  o.wobble_beats = 0.05;
  choreography plan;
  plan.num_counts = 32;
  for (int k = 0; k < 32; k += 4) {
    synth_unit u;
    u.first_count = k;
    u.num_counts = 4;
    u.arms = arm_pattern::arm_circles;
    u.feet = foot_rhythm::every_other_count;
    plan.units.push_back(u);
  }
  const testing::analysed_synth_take t = testing::plan_take(o, plan);
  const result<segmentation> s = segment(t.f, t.grid, segment_options{});
  ASSERT_TRUE(s) << s.error().describe();
  for (const boundary& b : s->boundaries)
    EXPECT_EQ(b.count % 8, 0u) << "a boundary inside a steady figure at count " << b.count;
}

// segment_options::select_by_sum on one take and grid, against the highest-first rule (off) on the
// same scores: every phrase start of the grid is kept; every two kept boundaries are at least
// min_gap_counts apart, but two phrase starts (a grid's phrase shift may put them closer); every
// other kept count reaches the threshold, and their summed (score - threshold) is at least the
// highest-first rule's. Returns whether the two rules kept different counts.
bool expect_sum_at_least_highest_first(const feature_set& f, const count_grid& g, segment_options by_sum,
                                       const std::string& where) {
  by_sum.select_by_sum = true;
  segment_options highest_first = by_sum;
  highest_first.select_by_sum = false;
  const result<segmentation> greedy = segment(f, g, highest_first);
  const result<segmentation> summed = segment(f, g, by_sum);
  EXPECT_TRUE(greedy && summed) << where;
  if (!greedy || !summed) return false;
  EXPECT_EQ(greedy->count_scores, summed->count_scores) << where;
  const double threshold = by_sum.score_threshold;
  const auto gain = [&](const segmentation& x) {
    double sum = 0.0;
    for (const boundary& b : x.boundaries) {
      if (g.is_phrase_start(b.count)) continue;
      EXPECT_GE(x.count_scores[b.count], threshold) << where << " count " << b.count;
      sum += x.count_scores[b.count] - threshold;
    }
    return sum;
  };
  for (std::size_t k = 0; k + 1 < g.size(); ++k) {
    if (!g.is_phrase_start(k)) continue;
    bool kept = false;
    for (const boundary& b : summed->boundaries) kept = kept || b.count == k;
    EXPECT_TRUE(kept) << "phrase start " << k << ", " << where;
  }
  const auto gap = static_cast<std::size_t>(by_sum.min_gap_counts);
  for (std::size_t i = 0; i < summed->boundaries.size(); ++i)
    for (std::size_t j = i + 1; j < summed->boundaries.size(); ++j) {
      const std::size_t a = summed->boundaries[i].count, b = summed->boundaries[j].count;
      if (g.is_phrase_start(a) && g.is_phrase_start(b)) continue;
      EXPECT_GE(b - a, gap) << "counts " << a << " and " << b << ", " << where;
    }
  EXPECT_GE(gain(*summed), gain(*greedy) - 1e-9) << where;
  return summed->boundaries.size() != greedy->boundaries.size() ||
         !std::equal(summed->boundaries.begin(), summed->boundaries.end(), greedy->boundaries.begin(),
                     [](const boundary& a, const boundary& b) { return a.count == b.count; });
}

// segment_options::select_by_sum: the boundaries are the set, every two at least min_gap_counts
// apart and the phrase starts in it, with the largest sum of (score - threshold) over the counts
// that reach the threshold; at least the sum the highest-first rule gets, on the same scores.
TEST(cues_on_synth, selecting_by_sum_keeps_the_gap_and_the_largest_sum) {
  synth_suite s;
  s.family = move_family::wide;
  std::size_t differ = 0;
  // Tuning seeds, clean and noisy (with the defaults of 2026-12-24 night the two rules differ on
  // the clean ones only).
  for (const auto& [first, last, jitter] :
       {std::tuple<std::uint64_t, std::uint64_t, double>{1025, 1048, 0.0}, {1125, 1172, 1.0}}) {
    s.jitter_deg = jitter;
    s.wobble_beats = jitter > 0.0 ? 0.05 : 0.0;
    for (std::uint64_t seed = first; seed <= last; ++seed) {
      const testing::analysed_synth_take t = testing::suite_take(s, seed);
      differ +=
          expect_sum_at_least_highest_first(t.f, t.grid, segment_options{}, "seed " + std::to_string(seed));
    }
  }
  EXPECT_GE(differ, 1u) << "the two rules never differed: the test shows nothing";
}

// The same on grids whose phrase starts are not 8 counts apart, as an estimated grid's are where
// the dance shifts its 8-count (count_grid::with_phrase_starts): a 4-count phrase, phrase starts
// one count apart (closer than the gap), with gaps of 2 to 4 counts. Forcing the phrase starts into
// the programme (before c515dd3) let one crowd out its choices: under the highest-first sum on 13
// of these 432 grids (23 differ from the highest-first rule now).
TEST(cues_on_synth, selecting_by_sum_on_shifted_phrase_starts) {
  synth_suite s;
  s.family = move_family::wide;
  s.jitter_deg = 1.0;
  s.wobble_beats = 0.05;
  const std::vector<std::vector<std::size_t>> shifts = {
      {0, 8, 12, 20, 28}, {0, 8, 9, 17, 25}, {0, 4, 12, 13, 21, 29}, {0, 3, 11, 19, 20, 28}};
  std::size_t differ = 0, grids = 0;
  for (std::uint64_t seed = 1101; seed <= 1136; ++seed) {  // tuning seeds
    const testing::analysed_synth_take t = testing::suite_take(s, seed);
    ASSERT_GE(t.grid.size(), 30u);
    for (const std::vector<std::size_t>& starts : shifts) {
      const result<count_grid> g = t.grid.with_phrase_starts(starts);
      ASSERT_TRUE(g) << g.error().describe();
      for (int gap = 2; gap <= 4; ++gap) {
        segment_options o;
        o.min_gap_counts = gap;
        std::string where = "seed " + std::to_string(seed) + ", gap " + std::to_string(gap) + ", starts";
        for (std::size_t p : starts) where += " " + std::to_string(p);
        differ += expect_sum_at_least_highest_first(t.f, *g, o, where);
        ++grids;
      }
    }
  }
  EXPECT_GE(differ, 1u) << "the two rules never differed on " << grids << " grids: the test shows nothing";
}

TEST(cues_on_synth, render_rejects_a_plan_with_a_gap) {
  choreography plan;
  plan.num_counts = 8;
  synth_unit a;
  a.first_count = 0;
  a.num_counts = 4;
  synth_unit b = a;
  b.first_count = 5;
  b.num_counts = 3;
  plan.units = {a, b};
  const result<synth_dance> d = render_dance(synth_options{}, plan);
  ASSERT_FALSE(d);
  EXPECT_EQ(d.error().code, error_code::value);
}

}  // namespace
}  // namespace dancecut
