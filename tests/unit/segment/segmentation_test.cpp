// The segmentation's own calls (segmentation.h): method names round-trip, cue bits name
// themselves, segments cover the grid from count 0 to the last count from any sorted boundaries,
// and segment() refuses a grid that does not fit the features.
#include "dancecut/segment/segmentation.h"

#include <gtest/gtest.h>

#include <limits>
#include <string>
#include <string_view>
#include <vector>

#include "dancecut/features/feature_set.h"
#include "dancecut/segment/count_grid.h"
#include "dancecut/synth/dancer.h"

namespace dancecut {
namespace {

TEST(segmentation_names, methods_and_cues) {
  ASSERT_FALSE(all_methods().empty());
  for (method m : all_methods()) EXPECT_EQ(method_from_name(method_name(m)), m);
  EXPECT_FALSE(method_from_name("no_such_method").has_value());
  EXPECT_TRUE(cue_names(0).empty());
  const std::vector<std::string_view> two = cue_names(cue_tempo | cue_level);
  ASSERT_EQ(two.size(), 2u);
  EXPECT_NE(two[0], two[1]);
  for (std::uint32_t bit = 1; bit <= cue_arm_shape; bit <<= 1) EXPECT_EQ(cue_names(bit).size(), 1u) << bit;
}

count_grid grid_of(std::size_t counts) {
  // 120 BPM from 0 s at 40 fps: count k at frame 20 k.
  auto g = count_grid::from_tempo(120.0, 0.0, 0.025, 20 * (counts - 1) + 1);
  EXPECT_TRUE(g) << g.error().describe();
  return *g;
}

boundary at(const count_grid& g, std::size_t k, std::uint32_t cues) {
  boundary b;
  b.count = k;
  b.frame = g.frame(k);
  b.time_s = g.time_s(k);
  b.cues = cues;
  return b;
}

TEST(segments_from_boundaries, cover_count_zero_to_the_last_count) {
  const count_grid g = grid_of(17);  // counts 0..16
  ASSERT_EQ(g.size(), 17u);
  // No boundary at 0: the first segment starts there without cues; a boundary on the last count
  // starts no segment.
  const std::vector<boundary> b = {at(g, 4, cue_symmetry), at(g, 8, cue_tempo), at(g, 16, cue_tempo)};
  const std::vector<segment_span> s = segments_from_boundaries(b, g);
  ASSERT_EQ(s.size(), 3u);
  EXPECT_EQ(s[0].start_count, 0u);
  EXPECT_EQ(s[0].cues, 0u);
  EXPECT_EQ(s[0].end_count, 4u);
  EXPECT_EQ(s[1].start_count, 4u);
  EXPECT_EQ(s[1].cues, cue_symmetry);
  EXPECT_EQ(s[2].start_count, 8u);
  EXPECT_EQ(s[2].end_count, 16u);
  EXPECT_EQ(s[2].end_frame, g.frame(16));
  EXPECT_DOUBLE_EQ(s[1].start_s, g.time_s(4));
  // A boundary at 0 starts the first segment with its cues; none at all: one segment.
  const std::vector<boundary> zero = {at(g, 0, cue_tempo)};
  const std::vector<segment_span> one = segments_from_boundaries(zero, g);
  ASSERT_EQ(one.size(), 1u);
  EXPECT_EQ(one[0].cues, cue_tempo);
  EXPECT_EQ(one[0].end_count, 16u);
  EXPECT_EQ(segments_from_boundaries({}, g).size(), 1u);
}

TEST(segment, refuses_a_grid_that_does_not_fit_the_features) {
  synth_options so;
  so.choreography.num_phrases = 1;
  result<synth_dance> d = synthesize_dance(so);
  ASSERT_TRUE(d);
  result<feature_set> f = extract_features(d->dance);
  ASSERT_TRUE(f);
  // Another frame time.
  auto other = count_grid::from_tempo(so.bpm, so.start_s, 1.0 / 60.0, d->dance.num_frames);
  ASSERT_TRUE(other);
  result<segmentation> s = segment(*f, *other, segment_options{});
  ASSERT_FALSE(s);
  EXPECT_EQ(s.error().code, error_code::usage) << s.error().describe();
  // The grid that fits segments, and its segments cover it.
  auto fits = count_grid::from_tempo(so.bpm, so.start_s, d->dance.frame_time_s, d->dance.num_frames);
  ASSERT_TRUE(fits);
  result<segmentation> ok = segment(*f, *fits, segment_options{});
  ASSERT_TRUE(ok) << ok.error().describe();
  ASSERT_FALSE(ok->segments.empty());
  EXPECT_EQ(ok->segments.front().start_count, 0u);
  EXPECT_EQ(ok->segments.back().end_count, fits->size() - 1);
  // An option out of range: a value error naming it.
  segment_options bad;
  bad.score_threshold = std::numeric_limits<double>::quiet_NaN();
  result<segmentation> refused = segment(*f, *fits, bad);
  ASSERT_FALSE(refused);
  EXPECT_EQ(refused.error().code, error_code::value);
}

// segment_options::body_texture_held_min is a held-change median in steps, 0 (off) up to 1
// exclusive (body_cues.cpp): segment() refuses a value outside with a value error naming it, and
// segments with the ends it allows.
TEST(segment, refuses_body_texture_held_min_out_of_range) {
  synth_options so;
  so.choreography.num_phrases = 1;
  so.choreography.family = move_family::wide;
  result<synth_dance> d = synthesize_dance(so);
  ASSERT_TRUE(d);
  result<feature_set> f = extract_features(d->dance);
  ASSERT_TRUE(f);
  auto g = count_grid::from_tempo(so.bpm, so.start_s, d->dance.frame_time_s, d->dance.num_frames);
  ASSERT_TRUE(g);
  for (const double v : {-0.1, 1.0, 1.5, std::numeric_limits<double>::quiet_NaN(),
                         std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()}) {
    segment_options bad;
    bad.body_texture_held_min = v;
    const result<segmentation> s = segment(*f, *g, bad);
    EXPECT_FALSE(s) << v;
    if (s) continue;
    EXPECT_EQ(s.error().code, error_code::value) << v;
    EXPECT_NE(s.error().message.find("body_texture_held_min"), std::string::npos) << s.error().describe();
  }
  for (const double v : {0.0, 0.5, 0.999}) {
    segment_options fine;
    fine.body_texture_held_min = v;
    const result<segmentation> s = segment(*f, *g, fine);
    EXPECT_TRUE(s) << v << ": " << s.error().describe();
  }
}

}  // namespace
}  // namespace dancecut
