// The tempo request -> count grid path (include/dancecut/analysis/tempo_request.h): an estimate's
// 4-count phrase shifts reach the grid and the segmentation.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <vector>

#include "dancecut/analysis/tempo_request.h"
#include "dancecut/segment/segmentation.h"
#include "dancecut/synth/dancer.h"

namespace dancecut {
namespace {

// An estimate at 120 BPM from t = 1 s with a 4-count phrase from beat 16 (count 1s at 0, 8, 16,
// 20, 28).
rhythm_estimate shifted_estimate() {
  rhythm_estimate e;
  e.bpm = 120.0;
  for (int k = 0; k < 36; ++k) e.beat_times_s.push_back(1.0 + 0.5 * k);
  e.count0_s = 1.0;
  e.phrase_offset_beats = 0;
  e.phrase_start_beats = {0, 8, 16, 20, 28};
  e.shifts.push_back({20, e.beat_times_s[20], 0.8});
  return e;
}

TEST(count_grid_from_estimate, shifts_become_phrase_starts) {
  const rhythm_estimate e = shifted_estimate();
  result<count_grid> g = count_grid_from_estimate(e, 0.025, 800);
  ASSERT_TRUE(g) << g.error().message;
  std::vector<std::size_t> starts;
  for (std::size_t k = 0; k < g->size(); ++k)
    if (g->is_phrase_start(k)) starts.push_back(k);
  EXPECT_EQ(starts, (std::vector<std::size_t>{0, 8, 16, 20, 28}));
  EXPECT_EQ(g->label(19), "3.4");  // the 4-count phrase ends on its 4th count
  EXPECT_EQ(g->label(20), "4.1");
  EXPECT_EQ(g->label(27), "4.8");
}

TEST(count_grid_from_estimate, an_unsure_shift_leaves_the_8_count_grid) {
  rhythm_estimate e = shifted_estimate();
  e.shifts.front().confidence = 0.2;  // under shift_min_confidence (0.5)
  result<count_grid> g = count_grid_from_estimate(e, 0.025, 800);
  ASSERT_TRUE(g);
  EXPECT_TRUE(g->phrase_starts().empty());
  EXPECT_TRUE(g->is_phrase_start(24));
  EXPECT_FALSE(g->is_phrase_start(20));
  result<count_grid> all = count_grid_from_estimate(e, 0.025, 800, 8, {}, 0.0);  // every shift counts
  ASSERT_TRUE(all);
  EXPECT_TRUE(all->is_phrase_start(20));
}

TEST(count_grid_from_estimate, a_given_offset_or_4_count_phrases_keep_the_regular_rule) {
  const rhythm_estimate e = shifted_estimate();
  result<count_grid> g = count_grid_from_estimate(e, 0.025, 800, 8, 2);
  ASSERT_TRUE(g);
  EXPECT_TRUE(g->phrase_starts().empty());
  EXPECT_TRUE(g->is_phrase_start(10));
  EXPECT_FALSE(g->is_phrase_start(20));
  result<count_grid> four = count_grid_from_estimate(e, 0.025, 800, 4);
  ASSERT_TRUE(four);
  EXPECT_TRUE(four->phrase_starts().empty());
}

TEST(count_grid_from_estimate, beats_before_capture_time_0_move_the_indices) {
  rhythm_estimate e = shifted_estimate();
  for (double& t : e.beat_times_s) t -= 2.25;  // beats 0..2 fall before 0 s
  result<count_grid> g = count_grid_from_estimate(e, 0.025, 800);
  ASSERT_TRUE(g) << g.error().message;
  EXPECT_TRUE(g->is_phrase_start(5));   // beat 8
  EXPECT_TRUE(g->is_phrase_start(13));  // beat 16
  EXPECT_TRUE(g->is_phrase_start(17));  // beat 20, after the shift
  EXPECT_FALSE(g->is_phrase_start(21));
}

TEST(count_grid_from_estimate, segmentation_cuts_on_the_shifted_phrase_starts) {
  synth_options so;
  so.bpm = 120.0;
  so.start_s = 1.0;
  so.choreography.num_phrases = 5;
  result<synth_dance> d = synthesize_dance(so);
  ASSERT_TRUE(d) << d.error().message;
  result<analysed_motion> a = analyse_motion(d->dance);
  ASSERT_TRUE(a) << a.error().message;
  result<count_grid> g = count_grid_from_estimate(shifted_estimate(), d->dance.frame_time_s, d->dance.num_frames);
  ASSERT_TRUE(g);
  segment_options o;
  o.which = method::tempo;
  result<segmentation> s = segment(*a->features, *g, o);
  ASSERT_TRUE(s) << s.error().message;
  std::vector<std::size_t> cuts;
  for (const boundary& b : s->boundaries) cuts.push_back(b.count);
  EXPECT_NE(std::find(cuts.begin(), cuts.end(), 20), cuts.end());
  EXPECT_EQ(std::find(cuts.begin(), cuts.end(), 24), cuts.end());
}

TEST(tempo_request, validate_names_the_option) {
  tempo_request t;
  t.phrase_length = 6;
  EXPECT_NE(t.validate().error().message.find("--phrase"), std::string::npos);
  t = {};
  t.beats_path = "beats.txt";
  t.bpm = 120.0;
  EXPECT_EQ(t.validate().error().code, error_code::usage);
  t = {};
  t.bpm = -3.0;
  EXPECT_NE(t.validate().error().message.find("--bpm"), std::string::npos);
  t = {};
  t.rhythm.prior_octaves = 0.0;
  EXPECT_NE(t.validate().error().message.find("prior_octaves"), std::string::npos);
  t = {};
  t.rhythm.min_bpm = 150.0;
  t.rhythm.max_bpm = 100.0;
  EXPECT_NE(t.validate().error().message.find("max_bpm"), std::string::npos);
  EXPECT_TRUE(tempo_request{}.validate());
  EXPECT_TRUE(tempo_request{}.estimates());
}

synth_options short_dance_options() {
  synth_options so;
  so.choreography.num_phrases = 2;
  return so;
}

// A synthetic dance analysed for its features only (no tempo signals).
result<analysed_motion> analysed_without_signals(const synth_options& so) {
  result<synth_dance> d = synthesize_dance(so);
  if (!d) return d.error();
  analysis_options ao;
  ao.want_tempo_signals = false;
  return analyse_motion(d->dance, ao);
}

TEST(resolve_tempo, an_unreadable_beat_file_is_an_error) {
  const synth_options so = short_dance_options();
  result<analysed_motion> a = analysed_without_signals(so);
  ASSERT_TRUE(a) << a.error().message;
  tempo_request t;
  t.beats_path = std::filesystem::temp_directory_path() / "dancecut_no_such_beats_file.txt";
  result<resolved_tempo> r = resolve_tempo(*a, t);
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().code, error_code::io);
  EXPECT_EQ(r.error().file, t.beats_path->string());
}

TEST(resolve_tempo, given_tempo_needs_no_signals_and_estimating_without_them_fails) {
  const synth_options so = short_dance_options();
  result<analysed_motion> a = analysed_without_signals(so);
  ASSERT_TRUE(a) << a.error().message;
  tempo_request t;
  t.bpm = so.bpm;
  t.start_s = so.start_s;
  result<resolved_tempo> r = resolve_tempo(*a, t);
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_EQ(r->source.kind, tempo_kind::manual);
  EXPECT_NEAR(r->grid.bpm(), so.bpm, 1e-9);
  EXPECT_FALSE(resolve_tempo(*a, tempo_request{}));
}

}  // namespace
}  // namespace dancecut
