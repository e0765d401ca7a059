// The full segmentation methods on synthetic dances with known boundaries (docs/evaluation.md has
// the measured tables these thresholds come from).
#include <gtest/gtest.h>

#include <cstdint>
#include <set>
#include <utility>
#include <vector>

#include "analysed_take.h"
#include "dancecut/bvh/reader.h"
#include "dancecut/eval/evaluate.h"
#include "dancecut/eval/take_agreement.h"
#include "dancecut/features/feature_set.h"
#include "dancecut/segment/count_grid.h"
#include "dancecut/segment/segmentation.h"
#include "dancecut/synth/dancer.h"
#include "test_support.h"

namespace dancecut {
namespace {

struct run_result {
  synth_dance dance;
  segmentation seg;
  std::vector<boundary_point> truth, predicted;
  std::int64_t last_count = 0;
};

synth_options dance_options(std::uint64_t seed, double noise) {
  synth_options o;
  o.bpm = 120.0 + 5.0 * static_cast<double>(seed % 4);  // 120..135 BPM
  o.fps = seed % 2 == 0 ? 40.0 : 60.0;
  o.start_s = 1.5;
  o.choreography.num_phrases = 4;
  o.choreography.seed = seed;
  o.jitter_deg = 1.0 * noise;
  o.wobble_beats = 0.05 * noise;
  o.behind_beat_s = 0.03 * noise;
  return o;
}

run_result run(const synth_options& o, method which) {
  run_result r;
  auto d = synthesize_dance(o);
  EXPECT_TRUE(d) << d.error().describe();
  r.dance = std::move(*d);
  auto f = extract_features(r.dance.dance);
  EXPECT_TRUE(f) << f.error().describe();
  auto g = count_grid::from_tempo(o.bpm, o.start_s, r.dance.dance.frame_time_s, r.dance.dance.num_frames);
  EXPECT_TRUE(g) << g.error().describe();
  EXPECT_EQ(g->size(), static_cast<std::size_t>(r.dance.plan.num_counts) + 1) << "the grid should end on the last count";
  segment_options so;
  so.which = which;
  auto s = segment(*f, *g, so);
  EXPECT_TRUE(s) << s.error().describe();
  r.seg = std::move(*s);
  for (std::size_t i = 0; i < r.dance.boundary_counts.size(); ++i) {
    r.truth.push_back({r.dance.boundary_counts[i], r.dance.boundary_times_s[i]});
  }
  for (const boundary& b : r.seg.boundaries) r.predicted.push_back({static_cast<std::int64_t>(b.count), b.time_s});
  r.last_count = static_cast<std::int64_t>(g->size()) - 1;
  return r;
}

// Micro-averaged count-exact score of a method over several seeds.
detection_score pooled(method which, double noise, std::uint64_t first_seed, int n) {
  std::size_t hits = 0, nref = 0, nest = 0;
  for (std::uint64_t seed = first_seed; seed < first_seed + static_cast<std::uint64_t>(n); ++seed) {
    const run_result r = run(dance_options(seed, noise), which);
    const boundary_evaluation e = evaluate_boundaries(r.truth, r.predicted, 0, r.last_count);
    hits += e.results[0].score.hits;
    nref += e.results[0].score.num_reference;
    nest += e.results[0].score.num_estimated;
  }
  return make_detection_score(hits, nref, nest);
}

TEST(methods_on_synth, dancecut_recovers_clean_units) {
  const detection_score s = pooled(method::dancecut, 0.0, 1, 6);
  EXPECT_GE(s.f1, 0.95) << "P " << s.precision << " R " << s.recall << " over " << s.num_reference << " boundaries";
}

TEST(methods_on_synth, dancecut_beats_okada2015) {
  // The default method must be better than the paper's on the same dances, clean and noisy (the
  // defaults were chosen on other seeds, 201-220 and 301-320; docs/segmentation.md).
  for (double noise : {0.0, 1.0}) {
    const std::uint64_t first = noise == 0.0 ? 1 : 101;
    const detection_score d = pooled(method::dancecut, noise, first, 6);
    const detection_score k = pooled(method::okada2015, noise, first, 6);
    EXPECT_GT(d.f1, k.f1) << "noise " << noise << ": dancecut " << d.f1 << " vs okada2015 " << k.f1;
  }
}

TEST(methods_on_synth, dancecut_under_noise) {
  // jitter 1 deg, wobble 0.05 beat, 30 ms behind the beat.
  const detection_score s = pooled(method::dancecut, 1.0, 101, 6);
  EXPECT_GE(s.f1, 0.85) << "P " << s.precision << " R " << s.recall << " over " << s.num_reference << " boundaries";
}

TEST(methods_on_synth, rule1_has_recall_one_on_phrase_starts) {
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    for (method which : {method::tempo, method::okada2015}) {
      const run_result r = run(dance_options(seed, 1.0), which);
      std::set<std::int64_t> predicted;
      for (const auto& p : r.predicted) predicted.insert(p.count);
      for (std::int64_t k = 8; k < r.last_count; k += 8) {
        EXPECT_TRUE(predicted.count(k)) << method_name(which) << " seed " << seed << " misses phrase start " << k;
      }
    }
  }
}

TEST(methods_on_synth, tempo_alone_is_exactly_the_phrase_starts) {
  const run_result r = run(dance_options(4, 0.0), method::tempo);
  std::vector<std::int64_t> counts;
  for (const auto& p : r.predicted) counts.push_back(p.count);
  std::vector<std::int64_t> expected;
  for (std::int64_t k = 0; k <= r.last_count; k += 8) expected.push_back(k);
  // The grid's last count (32) is a phrase start too; methods may or may not list count 0 / last.
  std::vector<std::int64_t> inner, inner_expected;
  for (auto c : counts) if (c > 0 && c < r.last_count) inner.push_back(c);
  for (auto c : expected) if (c > 0 && c < r.last_count) inner_expected.push_back(c);
  EXPECT_EQ(inner, inner_expected);
}

TEST(methods_on_synth, okada2015_finds_symmetry_switches_with_rhythm_changes) {
  // Every boundary inside a phrase switches symmetry and changes the foot period: the paper's
  // rules 1-3 should find nearly all of them.
  std::size_t found = 0, total = 0;
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    synth_options o = dance_options(seed, 0.0);
    o.choreography.symmetry_switch_probability = 1.0;
    const run_result r = run(o, method::okada2015);
    std::set<std::int64_t> predicted;
    for (const auto& p : r.predicted) predicted.insert(p.count);
    for (const synth_unit& u : r.dance.plan.units) {
      if (u.first_count % 8 == 0) continue;
      ++total;
      found += predicted.count(u.first_count);
    }
  }
  ASSERT_GT(total, 5u);
  EXPECT_GE(static_cast<double>(found) / static_cast<double>(total), 0.9) << found << " of " << total;
}

TEST(methods_on_synth, even_landings_remove_symmetry_candidates) {
  // Arms switch symmetry but the feet keep their rhythm across the boundary: rule 3 sees even
  // landing intervals there and removes the candidate, so okada2015 finds fewer of these
  // boundaries than symmetry (rules 1 + 2) does.
  std::size_t removed = 0, found_sym = 0, found_okada = 0;
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    synth_options o = dance_options(seed, 0.0);
    o.choreography.symmetry_switch_probability = 1.0;
    o.choreography.rhythm_change_probability = 0.0;
    const run_result sym = run(o, method::symmetry);
    const run_result ok = run(o, method::okada2015);
    removed += ok.seg.removed_counts.size();
    const boundary_evaluation es = evaluate_boundaries(sym.truth, sym.predicted, 0, sym.last_count);
    const boundary_evaluation eo = evaluate_boundaries(ok.truth, ok.predicted, 0, ok.last_count);
    found_sym += es.results[0].score.hits;
    found_okada += eo.results[0].score.hits;
  }
  EXPECT_GT(removed, 0u);
  EXPECT_LT(found_okada, found_sym);
}

}  // namespace
}  // namespace dancecut

namespace dancecut {
namespace {

// The paper's known truth on the real dance (tests/unit/data/perfume/, docs/perfume-results.md):
// every method with rule 1 recalls all of it, and okada2015 removes few candidates (the paper: 1).
TEST(methods_on_perfume, phrase_start_truth_is_recalled) {
  DANCECUT_REQUIRE_SHARED(path, "perfume/aachan.bvh");
  auto m = read_bvh_file(path);
  ASSERT_TRUE(m) << m.error().describe();
  auto truth = read_truth_file(testing::test_data("perfume/okada2015_phrase_starts.txt"));
  ASSERT_TRUE(truth) << truth.error().describe();
  auto beats = read_beat_file(testing::test_data("perfume/counts_130bpm_2.8s.txt"));
  ASSERT_TRUE(beats) << beats.error().describe();
  auto f = extract_features(*m);
  ASSERT_TRUE(f) << f.error().describe();
  auto g = count_grid::from_beats(*beats, m->frame_time_s, m->num_frames);
  ASSERT_TRUE(g);
  ASSERT_EQ(g->size(), 113u);
  auto t = resolve_truth(truth->boundaries(), g->times_s(), truth->source);
  ASSERT_TRUE(t) << t.error().describe();
  ASSERT_EQ(t->size(), 15u);
  for (method which : {method::tempo, method::okada2015, method::dancecut}) {
    segment_options so;
    so.which = which;
    auto s = segment(*f, *g, so);
    ASSERT_TRUE(s);
    std::vector<boundary_point> pred;
    for (const boundary& b : s->boundaries) pred.push_back({static_cast<std::int64_t>(b.count), b.time_s});
    const boundary_evaluation e = evaluate_boundaries(*t, pred, 0, 112);
    EXPECT_EQ(e.results[0].score.recall, 1.0) << method_name(which);
    if (which == method::okada2015) {
      EXPECT_LE(s->removed_counts.size(), 6u);
    }
    if (which == method::dancecut) {
      // No two adjacent counts, and about as many boundaries as the paper's truth (23 inside).
      for (std::size_t i = 1; i < s->boundaries.size(); ++i)
        EXPECT_GE(s->boundaries[i].count - s->boundaries[i - 1].count, 2u);
      EXPECT_GE(e.predicted.size(), 15u);
      EXPECT_LE(e.predicted.size(), 32u);
    }
  }
}

// The three Perfume dancers perform one choreography together: the default method's inner
// boundaries (phrase starts left out) agree across them with a mean pairwise F1 of at least 0.6
// (the floor) over counts 1-119 and over each half, 1-59 and 60-119. The defaults were
// chosen on the synthetic tuning suites under the 32-boundary cap above, not on this agreement;
// measured 0.750 (halves 0.799 / 0.694), docs/evaluation.md "Agreement across takes".
TEST(methods_on_perfume, the_trio_agrees_on_the_default_cuts) {
  std::vector<take_boundaries> cuts;
  for (const char* name : {"perfume/aachan.bvh", "perfume/kashiyuka.bvh", "perfume/nocchi.bvh"}) {
    DANCECUT_REQUIRE_SHARED(path, name);
    const testing::analysed_take t = testing::perfume_take(path);
    auto s = segment(t.f, t.grid, segment_options{});
    ASSERT_TRUE(s) << s.error().describe();
    take_boundaries c;
    c.name = name;
    for (const boundary& b : s->boundaries) c.counts.push_back(static_cast<std::int64_t>(b.count));
    cuts.push_back(std::move(c));
  }
  for (const auto& [first, last] : {std::pair<std::int64_t, std::int64_t>{1, 119}, {1, 59}, {60, 119}}) {
    take_agreement_options o;
    o.first_count = first;
    o.last_count = last;
    for (std::int64_t c = 0; c <= last; c += 8) o.left_out.push_back(c);
    auto a = measure_take_agreement(cuts, o);
    ASSERT_TRUE(a) << a.error().describe();
    EXPECT_GE(a->mean_f1_exact, 0.6) << "counts " << first << "-" << last;
  }
}

}  // namespace
}  // namespace dancecut
