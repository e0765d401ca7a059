// The body cues' texture rule (segment_options::body_texture_factor, docs/segmentation.md 4): a
// kind of body change the dance shows on most counts (the Perfume dancers travel all the time) is
// scaled down by its median, and a dance that changes a kind at a few counts (the synthetic
// dancer, even with noise) is left exactly as it was. And the persistence rule
// (segment_options::body_persistence): a held change counts, a drift across the count does not.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <utility>
#include <vector>

#include "analysed_take.h"
#include "dancecut/eval/synth_suite.h"
#include "dancecut/features/feature_set.h"
#include "dancecut/segment/count_grid.h"
#include "dancecut/segment/segmentation.h"
#include "dancecut/synth/dancer.h"
#include "test_support.h"

namespace dancecut {
namespace {

// The body cues on the window means' change (persistence 0), so the ratios are the ones the
// texture is measured on.
segment_options cues_on(double texture) {
  segment_options o;
  o.body_cue_weight = 1.5;
  o.lead_switch_weight = 1.0;
  o.body_texture_factor = texture;
  o.body_persistence = 0.0;
  return o;
}

// The same with persistence 1: only the held part of a change counts.
segment_options held_cues() {
  segment_options o = cues_on(0.0);
  o.body_persistence = 1.0;
  return o;
}

double median_inner(const std::vector<double>& v) {
  std::vector<double> inner(v.begin() + 1, v.end() - 1);  // counts 1 .. K - 2 (the changes' range)
  std::nth_element(inner.begin(), inner.begin() + static_cast<std::ptrdiff_t>(inner.size() / 2), inner.end());
  return inner[inner.size() / 2];
}

TEST(body_texture, a_cue_the_dance_changes_on_most_counts_is_scaled_by_its_median) {
  DANCECUT_REQUIRE_SHARED(path, "perfume/aachan.bvh");
  const testing::analysed_take t = testing::perfume_take(path);
  auto off = segment(t.f, t.grid, cues_on(0.0));
  auto on = segment(t.f, t.grid, cues_on(4.0));
  ASSERT_TRUE(off && on);
  // The travel changes by more than the dead zone on most counts: its median becomes 1/4.
  ASSERT_GE(median_inner(off->body.travel_change), 0.5);
  EXPECT_NEAR(median_inner(on->body.travel_change), 0.25, 1e-9);
  // A kind under the dead zone at most counts (the level) is left alone.
  ASSERT_LT(median_inner(off->body.level_change), 0.5);
  EXPECT_EQ(on->body.level_change, off->body.level_change);
  EXPECT_LT(on->boundaries.size(), off->boundaries.size());
}

TEST(body_texture, leaves_the_synthetic_dancer_as_it_was) {
  const synth_suite s = testing::heavy_suite(move_family::wide);
  for (std::uint64_t seed : {101u, 102u}) {
    const testing::analysed_synth_take t = testing::suite_take(s, seed);
    auto off = segment(t.f, t.grid, cues_on(0.0));
    auto on = segment(t.f, t.grid, cues_on(4.0));
    ASSERT_TRUE(off && on);
    EXPECT_EQ(on->body.score, off->body.score) << "seed " << seed;
    EXPECT_EQ(on->count_scores, off->count_scores) << "seed " << seed;
  }
}

// The texture is measured on the window means' change whatever the persistence: with persistence 1
// a kind is divided by the same divisor (texture x its mean-change median) as with persistence 0.
TEST(body_texture, is_measured_on_the_mean_change_whatever_the_persistence) {
  DANCECUT_REQUIRE_SHARED(path, "perfume/aachan.bvh");
  const testing::analysed_take t = testing::perfume_take(path);
  const segment_options held = held_cues();
  segment_options held_textured = held;
  held_textured.body_texture_factor = 6.0;
  auto mean_off = segment(t.f, t.grid, cues_on(0.0));
  auto off = segment(t.f, t.grid, held);
  auto on = segment(t.f, t.grid, held_textured);
  ASSERT_TRUE(mean_off && off && on);
  const double median = median_inner(mean_off->body.travel_change);
  ASSERT_GE(median, 0.5);
  for (std::size_t k = 1; k + 1 < off->body.travel_change.size(); ++k)
    EXPECT_NEAR(on->body.travel_change[k], off->body.travel_change[k] / (6.0 * median), 1e-9)
        << "count " << k;
}

// Persistence (segment_options::body_persistence): a change held before and after the count keeps
// most of its ratio (the synthetic dancer's level, turn and travel changes keep >= 0.85 of it),
// while the Perfume dancers' turns and sways, which drift across the counts, lose most of theirs.
TEST(body_persistence, keeps_held_changes_and_drops_drifting_ones) {
  const segment_options mean_change = cues_on(0.0), held = held_cues();
  synth_suite s;
  s.family = move_family::wide;
  s.jitter_deg = 1.0;
  s.wobble_beats = 0.05;
  std::size_t checked = 0;
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    const testing::analysed_synth_take t = testing::suite_take(s, seed);
    auto a = segment(t.f, t.grid, mean_change);
    auto b = segment(t.f, t.grid, held);
    ASSERT_TRUE(a && b);
    for (std::size_t i = 1; i < t.dance.plan.units.size(); ++i) {
      const synth_unit& u = t.dance.plan.units[i];
      const auto k = static_cast<std::size_t>(u.first_count);
      const std::pair<std::uint32_t, const std::vector<double> body_cue_values::*> kinds[] = {
          {change_level, &body_cue_values::level_change},
          {change_direction, &body_cue_values::turn_change},
          {change_travel, &body_cue_values::travel_change}};
      for (const auto& [bit, field] : kinds) {
        if (u.changes != bit) continue;
        ++checked;
        EXPECT_GE((b->body.*field)[k], 0.85 * (a->body.*field)[k]) << "seed " << seed << " count " << k;
        EXPECT_GE((b->body.*field)[k], 1.0) << "seed " << seed << " count " << k;
      }
    }
  }
  EXPECT_GE(checked, 6u);
}

TEST(body_persistence, drops_the_perfume_dancers_drifting_turns_and_sways) {
  DANCECUT_REQUIRE_SHARED(path, "perfume/aachan.bvh");
  const testing::analysed_take t = testing::perfume_take(path);
  auto a = segment(t.f, t.grid, cues_on(0.0));
  auto b = segment(t.f, t.grid, held_cues());
  ASSERT_TRUE(a && b);
  // Measured: turn 0.20 -> 0.05, isolation 0.64 -> 0.21.
  EXPECT_LE(median_inner(b->body.turn_change), 0.5 * median_inner(a->body.turn_change));
  EXPECT_LE(median_inner(b->body.isolation_change), 0.5 * median_inner(a->body.isolation_change));
}

// segment_options::body_texture_held_min: a kind whose changes are held is no texture, however
// often the dance changes it. The synthetic dancer of tuning seed 1443 (wide, noisy) changes its
// travel so often that the travel's mean-change median reaches the dead zone, but each change is
// held (the held median stays under 0.15): the defaults leave its travel as it is, where the
// texture rule alone divided it by 6 x that median and lost its travel unit starts.
TEST(body_texture, held_changes_are_no_texture) {
  synth_suite s;
  s.family = move_family::wide;
  s.jitter_deg = 1.0;
  s.wobble_beats = 0.05;
  const testing::analysed_synth_take t = testing::suite_take(s, 1443);
  segment_options mean_change, no_texture, texture_alone;
  mean_change.body_persistence = 0.0;
  mean_change.body_texture_factor = 0.0;
  no_texture.body_texture_factor = 0.0;
  texture_alone.body_texture_held_min = 0.0;
  auto m = segment(t.f, t.grid, mean_change);
  auto d = segment(t.f, t.grid, segment_options{});
  auto n = segment(t.f, t.grid, no_texture);
  auto a = segment(t.f, t.grid, texture_alone);
  ASSERT_TRUE(m && d && n && a);
  ASSERT_GE(median_inner(m->body.travel_change), segment_options{}.body_dead_zone);
  ASSERT_LT(median_inner(n->body.travel_change), segment_options{}.body_texture_held_min);
  EXPECT_EQ(d->body.travel_change, n->body.travel_change);
  EXPECT_LT(*std::max_element(a->body.travel_change.begin(), a->body.travel_change.end()),
            *std::max_element(n->body.travel_change.begin(), n->body.travel_change.end()));
  const auto travel_hits = [&](const segmentation& x) {
    int hits = 0;
    for (const synth_unit& u : t.dance.plan.units) {
      if (u.changes != change_travel || u.first_count % 8 == 0) continue;
      for (const boundary& b : x.boundaries) hits += static_cast<int>(b.count) == u.first_count;
    }
    return hits;
  };
  EXPECT_GT(travel_hits(*d), travel_hits(*a));
}

// The Perfume dancers' travel drifts (its held median is over body_texture_held_min): the texture
// rescales it with the held-median rule as without it.
TEST(body_texture, drifting_changes_stay_texture) {
  DANCECUT_REQUIRE_SHARED(path, "perfume/aachan.bvh");
  const testing::analysed_take t = testing::perfume_take(path);
  segment_options texture_alone;
  texture_alone.body_texture_held_min = 0.0;
  auto d = segment(t.f, t.grid, segment_options{});
  auto a = segment(t.f, t.grid, texture_alone);
  ASSERT_TRUE(d && a);
  EXPECT_EQ(d->body.travel_change, a->body.travel_change);
  EXPECT_EQ(d->body.isolation_change, a->body.isolation_change);
}

}  // namespace
}  // namespace dancecut
