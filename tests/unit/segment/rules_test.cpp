// Rules 1-3 and the methods on hand-made feature sets (no motion needed).
#include <algorithm>
#include <cmath>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "dancecut/core/time.h"
#include "dancecut/segment/report.h"
#include "dancecut/segment/rules.h"
#include "dancecut/segment/segmentation.h"

namespace dancecut {
namespace {

// 120 BPM (beat 0.5 s) at 40 fps (20 frames per beat) from 1.0 s, 6 phrases.
constexpr double k_dt = 0.025;
constexpr std::size_t k_frames = 40 + 48 * 20 + 10;

count_grid grid() { return *count_grid::from_tempo(120.0, 1.0, k_dt, k_frames); }
std::size_t frame_of_count(double k) { return static_cast<std::size_t>(frame_at(1.0 + 0.5 * k, k_dt)); }

// A feature set with flat signals; tests add switches, landings and minima.
feature_set flat_features() {
  feature_set f;
  f.num_frames = k_frames;
  f.frame_time_s = k_dt;
  f.first_frame = 1;
  const std::size_t n = k_frames;
  f.left_elbow_deg.assign(n, 150.0);
  f.right_elbow_deg.assign(n, 150.0);
  f.symmetric_raw.assign(n, 1);
  f.symmetric.assign(n, 1);
  f.left_wrist_body_leg.assign(n, Eigen::Vector3d(0.3, 0.5, 0.1));
  f.right_wrist_body_leg.assign(n, Eigen::Vector3d(-0.3, 0.5, 0.1));
  f.weight_effort_rad_per_s.assign(n, 5.0);
  f.weight_effort_smooth_rad_per_s.assign(n, 5.0);
  for (foot_signals* ft : {&f.left_foot, &f.right_foot}) {
    ft->speed_leg_per_s.assign(n, 0.0);
    ft->accel_leg_per_s2.assign(n, 0.0);
    ft->height_leg.assign(n, 0.0);
    ft->contact.assign(n, 1);
  }
  return f;
}

std::vector<std::size_t> counts_of(const segmentation& s) {
  std::vector<std::size_t> out;
  for (const boundary& b : s.boundaries) out.push_back(b.count);
  return out;
}

TEST(rules, segment_options_validate_names_the_field) {
  EXPECT_TRUE(segment_options{}.validate().ok());
  segment_options o;
  o.beta_beats = 0.9;
  const status s = o.validate();
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.error().code, error_code::value);
  EXPECT_NE(s.error().message.find("beta_beats"), std::string::npos) << s.error().message;
  o = segment_options{};
  o.min_gap_counts = 0;
  ASSERT_FALSE(o.validate().ok());
  EXPECT_NE(o.validate().error().message.find("min_gap_counts"), std::string::npos);
  // The pose cues' options too.
  EXPECT_TRUE(every_cue_options().validate().ok());
  o = segment_options{};
  o.arm_shape_weight = -1.0;
  ASSERT_FALSE(o.validate().ok());
  EXPECT_NE(o.validate().error().message.find("arm_shape_weight"), std::string::npos);
  o = segment_options{};
  o.foot_phase_offset_counts = 2.0;
  ASSERT_FALSE(o.validate().ok());
  EXPECT_NE(o.validate().error().message.find("foot_phase_offset_counts"), std::string::npos);
  o = segment_options{};
  o.pose_samples_per_count = 0;
  ASSERT_FALSE(o.validate().ok());
  EXPECT_NE(o.validate().error().message.find("pose_samples_per_count"), std::string::npos);
}

TEST(rules, phrase_starts_every_8_counts) {
  EXPECT_EQ(phrase_start_counts(grid()), (std::vector<std::size_t>{0, 8, 16, 24, 32, 40, 48}));
}

TEST(rules, snapping_keeps_candidates_within_beta) {
  const count_grid g = grid();
  // Count 3 +- 4 frames (0.1 s, within 1/4 beat = 0.125 s), count 5 + 10 frames (the "and": dropped).
  const std::vector<std::size_t> frames = {frame_of_count(3) - 4, frame_of_count(3) + 4, frame_of_count(5) + 10,
                                           frame_of_count(6) + 5};
  EXPECT_EQ(snap_frames_to_counts(frames, g, 0.25), (std::vector<std::size_t>{3, 6}));
  EXPECT_EQ(snap_frames_to_counts(frames, g, 0.1), (std::vector<std::size_t>{}));
}

TEST(rules, even_rhythm_landings) {
  const count_grid g = grid();
  // Left on counts 1, 3, 5, right on 2, 4 (every count: even), then a hold until 9, then 10.
  const std::vector<std::size_t> left = {frame_of_count(1) + 2, frame_of_count(3) - 1, frame_of_count(5)};
  const std::vector<std::size_t> right = {frame_of_count(2), frame_of_count(4) + 3, frame_of_count(9),
                                          frame_of_count(10)};
  const auto l = rhythm_landings(left, right, g, 0.25, 0.125, 0.25);
  ASSERT_EQ(l.size(), 7u);
  std::vector<std::int64_t> counts;
  for (const landing& x : l) counts.push_back(x.count);
  EXPECT_EQ(counts, (std::vector<std::int64_t>{1, 2, 3, 4, 5, 9, 10}));
  EXPECT_EQ(even_rhythm_counts(l), (std::vector<std::size_t>{2, 3, 4}));
  EXPECT_FALSE(l[4].even);  // count 5: 1 beat before, 4 after
  EXPECT_EQ(l[0].foot, 0);
  EXPECT_EQ(l[1].foot, 1);
}

TEST(rules, both_feet_landing_together_are_one_event) {
  const count_grid g = grid();
  const std::vector<std::size_t> left = {frame_of_count(2), frame_of_count(4), frame_of_count(6)};
  const std::vector<std::size_t> right = {frame_of_count(2) + 1, frame_of_count(4), frame_of_count(6) + 1};
  const auto l = rhythm_landings(left, right, g, 0.25, 0.125, 0.25);
  ASSERT_EQ(l.size(), 3u);
  EXPECT_EQ(l[1].foot, 2);
  EXPECT_TRUE(l[1].even);
  EXPECT_EQ(even_rhythm_counts(l), (std::vector<std::size_t>{4}));
}

TEST(rules, unsnapped_landings_keep_their_time_and_remove_nothing) {
  const count_grid g = grid();
  // Landings on the "and" (half a beat off): none snaps, all keep their own time.
  const std::vector<std::size_t> left = {frame_of_count(1.5), frame_of_count(2.5), frame_of_count(3.5)};
  const auto l = rhythm_landings(left, {}, g, 0.25, 0.125, 0.25);
  ASSERT_EQ(l.size(), 3u);
  EXPECT_EQ(l[1].count, -1);
  EXPECT_TRUE(l[1].even);
  EXPECT_NEAR(l[1].time_s, time_at(static_cast<std::int64_t>(frame_of_count(2.5)), k_dt), 1e-12);
  EXPECT_TRUE(even_rhythm_counts(l).empty());
}

TEST(rules, remove_and_nearest_counts) {
  EXPECT_EQ(remove_counts(std::vector<std::size_t>{1, 3, 5, 7}, std::vector<std::size_t>{3, 7}),
            (std::vector<std::size_t>{1, 5}));
  const std::vector<std::size_t> frames = {frame_of_count(2) + 9, frame_of_count(4) - 3, 0};
  EXPECT_EQ(nearest_counts(frames, grid()), (std::vector<std::size_t>{0, 2, 4}));
}

TEST(methods, tempo_alone_recalls_every_8_count_boundary) {
  const feature_set f = flat_features();
  segment_options o;
  o.which = method::tempo;
  auto s = segment(f, grid(), o);
  ASSERT_TRUE(s) << s.error().describe();
  EXPECT_EQ(counts_of(*s), phrase_start_counts(grid()));
  for (const boundary& b : s->boundaries) EXPECT_EQ(b.cues, cue_tempo);
}

TEST(methods, okada2015_removes_symmetry_candidates_inside_an_even_rhythm) {
  feature_set f = flat_features();
  // Symmetry switches near counts 4, 11 and 20 (and one on the "and" of 13, dropped).
  for (double k : {4.0, 11.0, 13.5, 20.0}) f.symmetry_switches.push_back(frame_of_count(k) + 1);
  // Steps on every count 2..6 (even rhythm through count 4), and 18, 20, 23 (uneven at 20).
  for (double k : {2.0, 4.0, 6.0, 18.0}) f.left_foot.landings.push_back(frame_of_count(k));
  for (double k : {3.0, 5.0, 20.0, 23.0}) f.right_foot.landings.push_back(frame_of_count(k));
  std::sort(f.left_foot.landings.begin(), f.left_foot.landings.end());
  segment_options o;
  o.which = method::symmetry;
  auto sym = segment(f, grid(), o);
  ASSERT_TRUE(sym);
  EXPECT_EQ(sym->symmetry_candidates, (std::vector<std::size_t>{4, 11, 20}));
  o.which = method::okada2015;
  auto ok = segment(f, grid(), o);
  ASSERT_TRUE(ok);
  EXPECT_EQ(ok->removed_counts, (std::vector<std::size_t>{4}));
  EXPECT_EQ(counts_of(*ok), (std::vector<std::size_t>{0, 8, 11, 16, 20, 24, 32, 40, 48}));
  const auto b11 = std::find_if(ok->boundaries.begin(), ok->boundaries.end(), [](auto& b) { return b.count == 11; });
  EXPECT_EQ(b11->cues, cue_symmetry);
  // Rule 1 is never removed, even where the landings are even.
  f.left_foot.landings = {frame_of_count(6), frame_of_count(8), frame_of_count(10)};
  f.right_foot.landings = {frame_of_count(7), frame_of_count(9)};
  f.symmetry_switches = {frame_of_count(8)};
  auto ok2 = segment(f, grid(), o);
  ASSERT_TRUE(ok2);
  EXPECT_EQ(ok2->removed_counts, (std::vector<std::size_t>{8}));
  EXPECT_EQ(ok2->boundaries[1].count, 8u);
  EXPECT_EQ(ok2->boundaries[1].cues, cue_tempo);
}

TEST(methods, landing_and_shiratori_baselines) {
  feature_set f = flat_features();
  f.left_foot.landings = {frame_of_count(3), frame_of_count(5), frame_of_count(7)};
  f.effort_minima = {frame_of_count(2) + 3, frame_of_count(5) - 2, frame_of_count(12)};
  segment_options o;
  o.which = method::landing;
  auto l = segment(f, grid(), o);
  ASSERT_TRUE(l);
  EXPECT_EQ(counts_of(*l), (std::vector<std::size_t>{0, 3, 5, 7, 8, 16, 24, 32, 40, 48}));
  o.which = method::shiratori;
  auto s = segment(f, grid(), o);
  ASSERT_TRUE(s);
  EXPECT_EQ(counts_of(*s), (std::vector<std::size_t>{2, 5, 12}));
  o.which = method::shiratori_landing;
  auto sl = segment(f, grid(), o);
  ASSERT_TRUE(sl);
  EXPECT_EQ(counts_of(*sl), (std::vector<std::size_t>{2, 12}));  // 5 is inside the even 3-5-7 rhythm
  // Segments cover count 0 to the last count even when count 0 is no boundary.
  ASSERT_FALSE(sl->segments.empty());
  EXPECT_EQ(sl->segments.front().start_count, 0u);
  EXPECT_EQ(sl->segments.front().end_count, 2u);
  EXPECT_EQ(sl->segments.back().end_count, grid().size() - 1);
}

TEST(methods, dancecut_finds_a_foot_rhythm_change_with_the_arms_unchanged) {
  // From count 4 to count 8 the left foot hops (in the air for the second half of every count);
  // the arms do not change and there is no symmetry switch or landing cue. Only the foot novelty
  // sees the new unit at count 4 (off by default since the landing pattern, 2026-12-24: given
  // here at its weight before).
  feature_set f = flat_features();
  for (std::size_t k = 4; k < 8; ++k)
    for (std::size_t i = frame_of_count(static_cast<double>(k) + 0.5); i < frame_of_count(static_cast<double>(k + 1)); ++i) {
      f.left_foot.contact[i] = 0;
      f.left_foot.height_leg[i] = 0.2;
      f.left_foot.speed_leg_per_s[i] = 1.5;
    }
  segment_options o;
  o.which = method::dancecut;
  o.foot_novelty_weight = 0.75;
  auto s = segment(f, grid(), o);
  ASSERT_TRUE(s) << s.error().describe();
  auto c = counts_of(*s);
  EXPECT_TRUE(std::find(c.begin(), c.end(), 4u) != c.end());
  const auto b = std::find_if(s->boundaries.begin(), s->boundaries.end(), [](const boundary& x) { return x.count == 4; });
  ASSERT_NE(b, s->boundaries.end());
  EXPECT_TRUE(b->cues & cue_rhythm);
  // Without the foot novelty the change is invisible; okada2015 never sees it either.
  o.foot_novelty_weight = 0.0;
  s = segment(f, grid(), o);
  ASSERT_TRUE(s);
  c = counts_of(*s);
  EXPECT_TRUE(std::find(c.begin(), c.end(), 4u) == c.end());
  o.which = method::okada2015;
  s = segment(f, grid(), o);
  ASSERT_TRUE(s);
  c = counts_of(*s);
  EXPECT_TRUE(std::find(c.begin(), c.end(), 4u) == c.end());
}

TEST(methods, dancecut_keeps_the_stronger_of_adjacent_counts) {
  feature_set f = flat_features();
  // The arms change pose at count 4 (a clear change) and a symmetry switch lands at count 3 too.
  for (std::size_t i = frame_of_count(4); i < frame_of_count(8); ++i) {
    f.left_wrist_body_leg[i] = Eigen::Vector3d(0.6, 1.2, 0.4);
    f.left_elbow_deg[i] = 90.0;
    f.symmetric[i] = 0;
  }
  f.symmetry_switches = {frame_of_count(3)};
  segment_options o;
  o.which = method::dancecut;
  auto s = segment(f, grid(), o);
  ASSERT_TRUE(s) << s.error().describe();
  const auto c = counts_of(*s);
  EXPECT_TRUE(std::find(c.begin(), c.end(), 4u) != c.end());
  EXPECT_TRUE(std::find(c.begin(), c.end(), 3u) == c.end());
  for (std::size_t k : phrase_start_counts(grid())) EXPECT_TRUE(std::find(c.begin(), c.end(), k) != c.end()) << k;
  ASSERT_EQ(s->count_scores.size(), grid().size());
  EXPECT_GT(s->count_scores[4], s->count_scores[3]);
}

TEST(methods, names_and_bad_options) {
  for (method m : all_methods()) EXPECT_EQ(method_from_name(method_name(m)), m);
  EXPECT_EQ(method_from_name("shiratori_landing"), method::shiratori_landing);
  EXPECT_FALSE(method_from_name("nope"));
  segment_options o;
  o.beta_beats = 2.0;
  auto s = segment(flat_features(), grid(), o);
  ASSERT_FALSE(s);
  EXPECT_EQ(s.error().code, error_code::value);
  auto other = *count_grid::from_tempo(120.0, 1.0, 0.01, 3000);
  auto mismatch = segment(flat_features(), other, segment_options{});
  ASSERT_FALSE(mismatch);
  EXPECT_EQ(mismatch.error().code, error_code::usage);
}

TEST(report, json_has_the_documented_fields) {
  feature_set f = flat_features();
  f.symmetry_switches = {frame_of_count(4)};
  const count_grid g = grid();
  segment_options o;
  o.which = method::okada2015;
  f.floor_height = 2.5;
  auto s = segment(f, g, o);
  ASSERT_TRUE(s);
  report_context ctx;
  ctx.input_path = "dance.bvh";
  ctx.tempo.kind = tempo_kind::manual;
  ctx.tempo.description = "--bpm 120 --start 1";
  ctx.tempo.bpm = 120.0;
  ctx.tempo.start_s = 1.0;
  std::ostringstream out;
  write_segmentation_json(out, *s, f, g, ctx);
  const auto j = nlohmann::json::parse(out.str());
  EXPECT_EQ(j["format"], "dancecut-segments");
  EXPECT_EQ(j["version"], 1);
  EXPECT_EQ(j["input"]["path"], "dance.bvh");
  EXPECT_EQ(j["input"]["frames"], k_frames);
  EXPECT_DOUBLE_EQ(j["input"]["frame_time_s"].get<double>(), k_dt);
  EXPECT_EQ(j["tempo"]["source"], "manual");
  EXPECT_DOUBLE_EQ(j["tempo"]["bpm"].get<double>(), 120.0);
  EXPECT_EQ(j["method"], "okada2015");
  EXPECT_DOUBLE_EQ(j["parameters"]["segment"]["beta_beats"].get<double>(), 0.25);
  EXPECT_TRUE(j["parameters"]["features"].contains("alpha_s"));
  EXPECT_DOUBLE_EQ(j["input"]["floor_height"].get<double>(), 2.5);
  // Every parameter docs/formats/segments-json.md lists is there.
  for (const char* k : {"symmetry_threshold_deg", "alpha_s", "alpha_frames", "landing_speed_leg_per_s",
                        "takeoff_accel_leg_per_s2", "lift_height_leg", "landing_max_height_leg", "speed_smoothing_s",
                        "floor_percentile", "effort_smoothing_s", "effort_minima_half_window_s",
                        "include_reference_pose"})
    EXPECT_TRUE(j["parameters"]["features"].contains(k)) << k;
  for (const char* k : {"beta_beats", "landing_merge_beats", "even_tolerance_beats"})
    EXPECT_TRUE(j["parameters"]["segment"].contains(k)) << k;
  ASSERT_EQ(j["boundaries"].size(), s->boundaries.size());
  const auto& b = j["boundaries"][1];
  EXPECT_EQ(b["count"], 4);
  EXPECT_EQ(b["label"], "1.5");
  EXPECT_EQ(b["frame"], g.frame(4));
  EXPECT_DOUBLE_EQ(b["time_s"].get<double>(), 3.0);
  EXPECT_EQ(b["cues"][0], "symmetry");
  EXPECT_TRUE(b.contains("score"));
  ASSERT_EQ(j["segments"].size(), s->segments.size());
  EXPECT_EQ(j["segments"][0]["start_count"], 0);
  EXPECT_EQ(j["segments"][0]["end_count"], 4);
  std::ostringstream csv;
  write_segmentation_csv(csv, *s, g);
  EXPECT_EQ(csv.str().substr(0, csv.str().find('\n')), "count,label,frame,time_s,cues,score");
  std::ostringstream aud;
  write_segmentation_audacity(aud, *s, g);
  EXPECT_EQ(aud.str().substr(0, aud.str().find('\n')), "1.000000\t3.000000\t1.1-1.5 tempo");
}

}  // namespace
}  // namespace dancecut
