// One analysis per take (include/dancecut/analysis/analysed_motion.h): the features and the tempo's
// signals read from the one pass equal what the single-purpose entry points compute, and the
// estimate from an analysed motion equals the estimate from the motion.
#include "dancecut/analysis/analysed_motion.h"

#include <gtest/gtest.h>

#include <cmath>

#include "dancecut/features/body_signals.h"
#include "dancecut/synth/dancer.h"
#include "dancecut/tempo/rhythm.h"

namespace dancecut {
namespace {

synth_dance dance(double fps = 40.0, int phrases = 4) {
  synth_options so;
  so.bpm = 124.0;
  so.fps = fps;
  so.start_s = 1.5;
  so.jitter_deg = 1.0;
  so.choreography.num_phrases = phrases;
  result<synth_dance> d = synthesize_dance(so);
  EXPECT_TRUE(d) << d.error().message;
  return std::move(*d);
}

void expect_same(const std::vector<double>& a, const std::vector<double>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (std::isnan(a[i])) {
      EXPECT_TRUE(std::isnan(b[i])) << i;
    } else {
      EXPECT_EQ(a[i], b[i]) << i;
    }
  }
}

void expect_features_and_signals_match_the_single_purpose_calls(const synth_dance& d) {
  result<analysed_motion> a = analyse_motion(d.dance);
  ASSERT_TRUE(a) << a.error().message;
  ASSERT_TRUE(a->features && a->signals);
  result<feature_set> f = extract_features(d.dance);
  ASSERT_TRUE(f) << f.error().message;
  expect_same(a->features->left_elbow_deg, f->left_elbow_deg);
  expect_same(a->features->weight_effort_smooth_rad_per_s, f->weight_effort_smooth_rad_per_s);
  expect_same(a->features->right_foot.speed_leg_per_s, f->right_foot.speed_leg_per_s);
  EXPECT_EQ(a->features->left_foot.landings, f->left_foot.landings);
  result<motion_signals> s = compute_motion_signals(d.dance);
  ASSERT_TRUE(s) << s.error().message;
  ASSERT_EQ(a->signals->channels.size(), s->channels.size());
  for (std::size_t c = 0; c < s->channels.size(); ++c) expect_same(a->signals->channels[c].values, s->channels[c].values);
  EXPECT_EQ(a->signals->landing_times_s, s->landing_times_s);
  EXPECT_EQ(a->signals->first_frame, a->reference.present ? a->reference.frame + 1 : 0);
}

// The body signals read from the features' pass (without the tempo's signals: only the points
// the features read) equal those of extract_body_signals' own pass.
TEST(analyse_motion, body_signals_from_the_pass_match_their_own_pass) {
  const synth_dance d = dance();
  analysis_options o;
  o.want_tempo_signals = false;
  result<analysed_motion> a = analyse_motion(d.dance, o);
  ASSERT_TRUE(a) << a.error().message;
  const feature_set& f = *a->features;
  const body_signals own = extract_body_signals(d.dance, a->roles, f);
  const body_signals& shared = f.body_motion;
  ASSERT_FALSE(shared.head_tilt_deg.empty());
  expect_same(shared.hip_height_leg, own.hip_height_leg);
  expect_same(shared.heading_deg, own.heading_deg);
  expect_same(shared.floor_a_body, own.floor_a_body);
  expect_same(shared.floor_b_body, own.floor_b_body);
  expect_same(shared.hip_sway_leg, own.hip_sway_leg);
  expect_same(shared.chest_twist_deg, own.chest_twist_deg);
  expect_same(shared.head_tilt_deg, own.head_tilt_deg);
  std::size_t tilts = 0;
  for (double v : shared.head_tilt_deg) tilts += std::isfinite(v) ? 1 : 0;
  EXPECT_GT(tilts, shared.head_tilt_deg.size() / 2) << "the head tilt needs the neck and head in the pass";
}

TEST(analyse_motion, features_and_signals_match_the_single_purpose_calls) {
  expect_features_and_signals_match_the_single_purpose_calls(dance());
}

// Over 4096 frames the features and the signals are computed side by side (and the signals in
// chunks): the same numbers as each alone.
TEST(analyse_motion, long_take_computed_side_by_side_matches_the_single_purpose_calls) {
  const synth_dance d = dance(120.0, 12);
  ASSERT_GT(d.dance.num_frames, 4096u);
  expect_features_and_signals_match_the_single_purpose_calls(d);
}

TEST(analyse_motion, estimate_from_the_analysis_equals_the_estimate_from_the_motion) {
  const synth_dance d = dance();
  result<analysed_motion> a = analyse_motion(d.dance);
  ASSERT_TRUE(a);
  result<rhythm_estimate> from_analysis = estimate_rhythm(*a);
  result<rhythm_estimate> from_motion = estimate_rhythm(d.dance);
  ASSERT_TRUE(from_analysis && from_motion);
  EXPECT_EQ(from_analysis->bpm, from_motion->bpm);
  EXPECT_EQ(from_analysis->beat_times_s, from_motion->beat_times_s);
  EXPECT_EQ(from_analysis->phrase_start_beats, from_motion->phrase_start_beats);
  EXPECT_NEAR(from_analysis->bpm, 124.0, 124.0 * 0.02);
}

TEST(analyse_motion, parts_not_wanted_are_not_computed) {
  const synth_dance d = dance();
  analysis_options o;
  o.want_tempo_signals = false;
  result<analysed_motion> a = analyse_motion(d.dance, o);
  ASSERT_TRUE(a);
  EXPECT_TRUE(a->features.has_value());
  EXPECT_FALSE(a->signals.has_value());
  result<rhythm_estimate> r = estimate_rhythm(*a);
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().code, error_code::usage);
}

TEST(analysis_options, validate_names_the_field) {
  analysis_options o;
  EXPECT_TRUE(o.validate());
  o.signals.highpass_s = 0.0;
  ASSERT_FALSE(o.validate());
  EXPECT_NE(o.validate().error().message.find("highpass_s"), std::string::npos);
  o = {};
  o.features.alpha_s = -1.0;
  EXPECT_NE(o.validate().error().message.find("alpha_s"), std::string::npos);
}

TEST(rhythm_options, validate_rejects_a_zero_prior_width_and_an_empty_range) {
  rhythm_options o;
  EXPECT_TRUE(o.validate());
  o.prior_octaves = 0.0;
  EXPECT_NE(o.validate().error().message.find("prior_octaves"), std::string::npos);
  o = {};
  o.min_bpm = 200.0;
  o.max_bpm = 60.0;
  EXPECT_NE(o.validate().error().message.find("max_bpm"), std::string::npos);
  const synth_dance d = dance();
  EXPECT_FALSE(estimate_rhythm(d.dance, o));
}

}  // namespace
}  // namespace dancecut
