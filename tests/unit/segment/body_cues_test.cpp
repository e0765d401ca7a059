// The whole body's per-count cues (body_cues.h) on a synthetic dance of the wide family, whose
// unit starts inside phrases each change one known thing: the level cue fires at the starts that
// change the level and the turn cue at those that change the facing, and neither fires inside a
// unit (away from its edges); the values come one per count interval and the changes one per
// count; the options are checked by name.
#include "dancecut/segment/body_cues.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <string>

#include "dancecut/eval/synth_suite.h"
#include "dancecut/features/feature_set.h"
#include "dancecut/features/signal.h"
#include "dancecut/segment/count_grid.h"
#include "dancecut/segment/segmentation.h"
#include "dancecut/synth/dancer.h"
#include "integration/analysed_take.h"

namespace dancecut {
namespace {

TEST(compute_body_cues, level_and_turn_fire_where_the_dance_changes_them) {
  int level_starts = 0, level_found = 0, turn_starts = 0, turn_found = 0;
  int inside = 0, false_level = 0, false_turn = 0;
  for (std::uint64_t seed = 3; seed <= 6; ++seed) {
    synth_options so;
    so.bpm = 120.0;
    so.choreography.num_phrases = 12;
    so.choreography.seed = seed;
    so.choreography.family = move_family::wide;
    so.jitter_deg = 1.0;
    result<synth_dance> d = synthesize_dance(so);
    ASSERT_TRUE(d) << d.error().message;
    result<feature_set> f = extract_features(d->dance);
    ASSERT_TRUE(f);
    result<count_grid> g =
        count_grid::from_tempo(so.bpm, so.start_s, d->dance.frame_time_s, d->dance.num_frames);
    ASSERT_TRUE(g);
    const segment_options o;
    ASSERT_TRUE(check_body_cue_options(o));
    const body_cue_values c = compute_body_cues(*f, *g, o);
    ASSERT_EQ(c.level_leg.size(), g->size() - 1);
    ASSERT_EQ(c.level_change.size(), g->size());
    ASSERT_EQ(c.score.size(), g->size());
    std::vector<int> near_start(g->size(), 0);
    for (const synth_unit& u : d->plan.units) {
      for (int dk = -1; dk <= 1; ++dk) {
        const int k = u.first_count + dk;
        if (k >= 0 && k < static_cast<int>(g->size())) near_start[static_cast<std::size_t>(k)] = 1;
      }
      if (u.first_count % 8 == 0) continue;
      const auto k = static_cast<std::size_t>(u.first_count);
      if (u.changes == change_level) {
        ++level_starts;
        level_found += (body_cue_bits(c, k) & cue_level) != 0;
      }
      if (u.changes == change_direction) {
        ++turn_starts;
        turn_found += (body_cue_bits(c, k) & cue_turn) != 0;
      }
    }
    // Inside units, away from any start, neither cue fires.
    for (std::size_t k = 2; k + 2 < g->size(); ++k) {
      if (near_start[k]) continue;
      ++inside;
      false_level += (body_cue_bits(c, k) & cue_level) != 0;
      false_turn += (body_cue_bits(c, k) & cue_turn) != 0;
    }
  }
  ASSERT_GT(level_starts, 3);
  ASSERT_GT(turn_starts, 3);
  EXPECT_GE(level_found, level_starts - 1) << level_found << " of " << level_starts;
  EXPECT_GE(turn_found, turn_starts - 1) << turn_found << " of " << turn_starts;
  ASSERT_GT(inside, 50);
  EXPECT_EQ(false_level, 0);
  EXPECT_EQ(false_turn, 0);
}

// A new leading foot in a rhythm that goes on: steps on every other count whose lead changes at
// count 12 (the same foot lands on counts 10 and 12, two counts apart, after feet that
// alternated two counts apart), and syncopated steps whose lead changes at count 28 (the same
// foot on the "and"s of counts 27 and 28; the switch marks count 28, where its unit starts).
TEST(compute_body_cues, a_new_leading_foot_is_found_in_slow_and_syncopated_rhythms) {
  synth_options so;
  so.bpm = 120.0;
  so.fps = 40.0;
  so.start_s = 1.5;
  choreography plan;
  plan.num_counts = 32;
  const auto add = [&](int first, int n, foot_rhythm feet, int lead) {
    synth_unit u;
    u.first_count = first;
    u.num_counts = n;
    u.arms = arm_pattern::arm_circles;
    u.feet = feet;
    u.lead_foot = lead;
    plan.units.push_back(u);
  };
  add(0, 8, foot_rhythm::every_other_count, 0);
  add(8, 4, foot_rhythm::every_other_count, 0);
  add(12, 4, foot_rhythm::every_other_count, 1);
  add(16, 8, foot_rhythm::syncopated, 0);
  add(24, 4, foot_rhythm::syncopated, 0);
  add(28, 4, foot_rhythm::syncopated, 1);
  const testing::analysed_synth_take t = testing::plan_take(so, plan);
  const body_cue_values c = compute_body_cues(t.f, t.grid, segment_options{});
  for (std::size_t k = 1; k < 32; ++k)
    EXPECT_EQ(c.lead_switch[k], k == 12 || k == 28 ? 1 : 0) << "count " << k;
  // Only switches one count apart (the rule before) miss the slow one.
  segment_options short_only;
  short_only.lead_switch_max_counts = short_only.lead_switch_short_counts;
  const body_cue_values s = compute_body_cues(t.f, t.grid, short_only);
  EXPECT_EQ(s.lead_switch[12], 0);
  EXPECT_EQ(s.lead_switch[28], 1);
}

// The landing pattern (segment_options::landing_pattern_*): the same arms throughout and a new
// foot rhythm at counts 4 (steps on every other count), 12 (jumps), 14 (every count again), 20
// (every count after a hold) and 28 (on the "and"), with 1 degree of jitter and a wobble of 0.05
// beat: landings are left unmatched at each of them and at no other even count (steps on every
// other count alternate their feet from one 2-count window to the next: no change), and the
// default method cuts each of them.
TEST(compute_body_cues, the_landing_pattern_changes_where_the_feet_change_rhythm) {
  synth_options so;
  so.bpm = 120.0;
  so.fps = 40.0;
  so.start_s = 1.5;
  so.jitter_deg = 1.0;
  so.wobble_beats = 0.05;
  choreography plan;
  plan.num_counts = 32;
  const auto add = [&](int first, int n, foot_rhythm feet) {
    synth_unit u;
    u.first_count = first;
    u.num_counts = n;
    u.arms = arm_pattern::arm_circles;
    u.feet = feet;
    u.lead_foot = 0;
    plan.units.push_back(u);
  };
  add(0, 4, foot_rhythm::every_count);
  add(4, 4, foot_rhythm::every_other_count);
  add(8, 4, foot_rhythm::every_count);
  add(12, 2, foot_rhythm::jumps);
  add(14, 2, foot_rhythm::every_count);
  add(16, 4, foot_rhythm::hold);
  add(20, 8, foot_rhythm::every_count);
  add(28, 4, foot_rhythm::syncopated);
  const testing::analysed_synth_take t = testing::plan_take(so, plan);
  const segment_options o;
  const body_cue_values c = compute_body_cues(t.f, t.grid, o);
  ASSERT_EQ(c.landing_pattern_landings.size(), t.grid.size());
  EXPECT_EQ(c.landing_pattern_step_used, o.landing_pattern_step_landings);  // no texture here
  const std::vector<std::size_t> starts = {4, 12, 14, 20, 28};
  for (std::size_t k = 2; k <= 30; k += 2) {
    if (k % 8 == 0) continue;
    const bool start = std::find(starts.begin(), starts.end(), k) != starts.end();
    if (start)
      EXPECT_GE(c.landing_pattern_landings[k], 1.0) << "count " << k;
    else
      EXPECT_EQ(c.landing_pattern_landings[k], 0.0) << "count " << k;
  }
  for (std::size_t k = 1; k < 32; k += 2) EXPECT_EQ(c.landing_pattern_landings[k], 0.0) << "odd count " << k;
  const result<segmentation> s = segment(t.f, t.grid, o);
  ASSERT_TRUE(s);
  for (std::size_t k : starts) {
    bool cut = false;
    for (const boundary& b : s->boundaries) cut = cut || b.count == k;
    EXPECT_TRUE(cut) << "count " << k;
  }
  // Off, the method misses some of them (the test shows what the cue adds).
  segment_options off;
  off.landing_pattern_weight = 0.0;
  const result<segmentation> s0 = segment(t.f, t.grid, off);
  ASSERT_TRUE(s0);
  std::size_t found_off = 0;
  for (std::size_t k : starts)
    for (const boundary& b : s0->boundaries) found_off += b.count == k;
  EXPECT_LT(found_off, starts.size());
}

// The arm shape's texture applies only from its onset (arm_shape_texture_onset_leg): a synthetic
// dance under heavy noise whose arm changes reach 0.1-0.35 leg lengths at the texture percentile
// keeps the floor step, where the texture alone (onset 0) raised it; at an onset the dance
// reaches, the texture step is back. The foot pattern's texture does not depend on it.
TEST(compute_body_cues, arm_shape_texture_applies_from_its_onset) {
  const testing::analysed_synth_take t = testing::suite_take(testing::heavy_suite(move_family::wide), 1302);
  const segment_options o;
  const body_cue_values c = compute_body_cues(t.f, t.grid, o);
  ASSERT_GT(c.arm_shape_leg.size(), 8u);
  const std::span<const double> inner(c.arm_shape_leg.begin() + 1, c.arm_shape_leg.end() - 1);
  const double q = percentile(inner, o.pose_texture_percentile);
  // The dance sits where the rule matters: the texture step would exceed the floor step, but
  // the percentile is under the onset.
  ASSERT_GT(o.pose_texture_factor * q, 1.5 * o.arm_shape_step_leg) << "p25 " << q;
  ASSERT_LT(q, o.arm_shape_texture_onset_leg);
  EXPECT_EQ(c.arm_shape_step_used_leg, o.arm_shape_step_leg);
  for (std::size_t k = 0; k < c.arm_shape_leg.size(); ++k)
    EXPECT_DOUBLE_EQ(c.arm_shape_change[k], c.arm_shape_leg[k] / o.arm_shape_step_leg) << k;
  for (double onset : {0.0, q}) {
    segment_options always = o;
    always.arm_shape_texture_onset_leg = onset;
    const body_cue_values a = compute_body_cues(t.f, t.grid, always);
    EXPECT_DOUBLE_EQ(a.arm_shape_step_used_leg, o.pose_texture_factor * q) << "onset " << onset;
    EXPECT_EQ(a.foot_pattern_step_used_leg, c.foot_pattern_step_used_leg) << "onset " << onset;
  }
}

TEST(check_body_cue_options, names_the_option_out_of_range) {
  segment_options o;
  o.level_step_leg = 0.0;
  status s = check_body_cue_options(o);
  ASSERT_FALSE(s);
  EXPECT_EQ(s.error().code, error_code::value);
  EXPECT_NE(s.error().message.find("level_step_leg"), std::string::npos) << s.error().describe();
  o = segment_options{};
  o.body_window_counts = 0;
  s = check_body_cue_options(o);
  ASSERT_FALSE(s);
  EXPECT_NE(s.error().message.find("body_window_counts"), std::string::npos) << s.error().describe();
  o = segment_options{};
  o.landing_pattern_touchdown_height_leg = -0.01;
  s = check_body_cue_options(o);
  ASSERT_FALSE(s);
  EXPECT_NE(s.error().message.find("landing_pattern_touchdown_height_leg"), std::string::npos)
      << s.error().describe();
  o = segment_options{};
  o.arm_shape_texture_onset_leg = -0.1;
  s = check_body_cue_options(o);
  ASSERT_FALSE(s);
  EXPECT_NE(s.error().message.find("arm_shape_texture_onset_leg"), std::string::npos) << s.error().describe();
  o = segment_options{};
  o.landing_pattern_tolerance_counts = 1.5;
  s = check_body_cue_options(o);
  ASSERT_FALSE(s);
  EXPECT_NE(s.error().message.find("landing_pattern_tolerance_counts"), std::string::npos)
      << s.error().describe();
}

}  // namespace
}  // namespace dancecut
