// The body cues' texture rule (segment_options::body_texture_factor, docs/segmentation.md 4): a
// kind of body change the dance shows on most counts (the Perfume dancers travel all the time) is
// scaled down by its median, and a dance that changes a kind at a few counts (the synthetic
// dancer, even with noise) is left exactly as it was.
#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "dancecut/bvh/reader.h"
#include "dancecut/eval/synth_suite.h"
#include "dancecut/features/feature_set.h"
#include "dancecut/segment/count_grid.h"
#include "dancecut/segment/segmentation.h"
#include "test_support.h"

namespace dancecut {
namespace {

segment_options cues_on(double texture) {
  segment_options o;
  o.body_cue_weight = 1.5;
  o.lead_switch_weight = 1.0;
  o.body_texture_factor = texture;
  return o;
}

double median_inner(const std::vector<double>& v) {
  std::vector<double> inner(v.begin() + 1, v.end() - 1);  // counts 1 .. K - 2 (the changes' range)
  std::nth_element(inner.begin(), inner.begin() + static_cast<std::ptrdiff_t>(inner.size() / 2), inner.end());
  return inner[inner.size() / 2];
}

TEST(body_texture, a_cue_the_dance_changes_on_most_counts_is_scaled_by_its_median) {
  DANCECUT_REQUIRE_SHARED(path, "perfume/aachan.bvh");
  auto m = read_bvh_file(path);
  ASSERT_TRUE(m) << m.error().describe();
  auto f = extract_features(*m);
  ASSERT_TRUE(f) << f.error().describe();
  auto g = count_grid::from_tempo(130.0, 2.8, m->frame_time_s, m->num_frames);
  ASSERT_TRUE(g) << g.error().describe();
  auto off = segment(*f, *g, cues_on(0.0));
  auto on = segment(*f, *g, cues_on(4.0));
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
  synth_suite s;
  s.family = move_family::wide;
  s.jitter_deg = 1.5;
  s.wobble_beats = 0.1;
  s.behind_beat_s = 0.04;
  for (std::uint64_t seed : {101u, 102u}) {
    const synth_options so = suite_dance_options(s, seed);
    auto d = synthesize_dance(so);
    ASSERT_TRUE(d) << d.error().describe();
    auto f = extract_features(d->dance);
    ASSERT_TRUE(f) << f.error().describe();
    auto g = count_grid::from_tempo(so.bpm, so.start_s, d->dance.frame_time_s, d->dance.num_frames);
    ASSERT_TRUE(g) << g.error().describe();
    auto off = segment(*f, *g, cues_on(0.0));
    auto on = segment(*f, *g, cues_on(4.0));
    ASSERT_TRUE(off && on);
    EXPECT_EQ(on->body.score, off->body.score) << "seed " << seed;
    EXPECT_EQ(on->count_scores, off->count_scores) << "seed " << seed;
  }
}

}  // namespace
}  // namespace dancecut
