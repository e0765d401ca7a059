// extract_features on small motions built in code (and on the Perfume takes when present).
#include <cmath>

#include <gtest/gtest.h>

#include "dancecut/bvh/reader.h"
#include "dancecut/features/feature_set.h"
#include "dancecut/synth/perfume_skeleton.h"
#include "test_support.h"

namespace dancecut {
namespace {

std::size_t channel_of(const skeleton& s, const char* joint, channel c) {
  const int p = s.find(joint);
  EXPECT_GE(p, 0) << joint;
  const auto pp = static_cast<std::size_t>(p);
  for (std::size_t i = 0; i < s.channel_count[pp]; ++i)
    if (s.channels[s.channel_begin[pp] + i] == c) return s.channel_begin[pp] + i;
  ADD_FAILURE() << joint << " has no such channel";
  return 0;
}

// 40 fps: frame 0 a T-pose, then a standing pose (arms slightly down, bent the same), the left
// elbow bent to 90 degrees more during frames 41..80, and a hop (root up 15 cm) at frames 100..110.
motion test_motion() {
  motion m;
  m.skeleton = perfume_like_skeleton();
  m.frame_time_s = 0.025;
  m.num_frames = 160;
  m.source = "test";
  const std::size_t nc = m.skeleton.num_channels();
  m.values.assign(m.num_frames * nc, 0.0);
  const std::size_t ly = channel_of(m.skeleton, "LeftElbow", channel::y_rotation);
  const std::size_t ry = channel_of(m.skeleton, "RightElbow", channel::y_rotation);
  const std::size_t root_y = channel_of(m.skeleton, "Hips", channel::y_position);
  const double rest_y = 0.0;
  for (std::size_t f = 1; f < m.num_frames; ++f) {
    auto fr = m.frame(f);
    fr[root_y] = rest_y + 90.0;  // a standing height; the floor is estimated per file
    fr[ly] = 20.0;
    fr[ry] = -20.0;
    if (f >= 41 && f <= 80) fr[ly] = 100.0;
    if (f >= 100 && f <= 110) {
      const double ph = static_cast<double>(f - 100) / 10.0;
      fr[root_y] += 15.0 * std::sin(ph * 3.14159265358979);
    }
  }
  // Frame 0 stays all zero (a reference pose, as in every Perfume take), but at a different
  // height so it differs sharply from frame 1.
  return m;
}

TEST(extract_features, elbows_symmetry_and_a_hop) {
  const motion m = test_motion();
  auto r = extract_features(m);
  ASSERT_TRUE(r) << r.error().describe();
  const feature_set& f = *r;
  EXPECT_TRUE(f.reference.present) << f.reference.reason;
  EXPECT_EQ(f.first_frame, 1u);
  EXPECT_TRUE(std::isnan(f.left_elbow_deg[0]));
  EXPECT_EQ(f.alpha_frames, 7u);
  // The elbows are bent the same way outside 41..80 (symmetric), the left 80 degrees more inside.
  EXPECT_NEAR(f.left_elbow_deg[20], f.right_elbow_deg[20], 1e-6);
  EXPECT_NEAR(std::abs(f.left_elbow_deg[60] - f.right_elbow_deg[60]), 80.0, 1e-6);
  EXPECT_EQ(f.symmetric[20], 1);
  EXPECT_EQ(f.symmetric[60], 0);
  EXPECT_EQ(f.symmetry_switches, (std::vector<std::size_t>{41, 81}));
  // The hop: both toes leave the floor and land once, near the end of the hop.
  for (const foot_signals* ft : {&f.left_foot, &f.right_foot}) {
    ASSERT_EQ(ft->landings.size(), 1u);
    EXPECT_GE(ft->landings[0], 106u);
    EXPECT_LE(ft->landings[0], 114u);
    ASSERT_EQ(ft->takeoffs.size(), 1u);
    EXPECT_GE(ft->takeoffs[0], 96u);
    EXPECT_LE(ft->takeoffs[0], 104u);
    EXPECT_NEAR(ft->height_leg[50], 0.0, 1e-6);
    EXPECT_GT(ft->height_leg[105], 0.1);
  }
  // Weight Effort: zero while still, positive while the elbow moves.
  EXPECT_NEAR(f.weight_effort_rad_per_s[20], 0.0, 1e-9);
  EXPECT_GT(f.weight_effort_rad_per_s[41], 10.0);
}

TEST(extract_features, missing_roles_are_named) {
  motion m;
  m.skeleton.add_point("Hips", -1, {0, 0, 0}, false,
                       {channel::x_position, channel::y_position, channel::z_position, channel::z_rotation,
                        channel::x_rotation, channel::y_rotation});
  m.skeleton.add_point("Spine", 0, {0, 10, 0}, false, {channel::z_rotation, channel::x_rotation, channel::y_rotation});
  m.frame_time_s = 0.025;
  m.num_frames = 10;
  m.values.assign(10 * m.skeleton.num_channels(), 0.0);
  auto r = extract_features(m);
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().code, error_code::missing);
  EXPECT_NE(r.error().message.find("elbow"), std::string::npos) << r.error().message;
}

TEST(extract_features, rejects_bad_options_and_too_few_frames) {
  motion m = test_motion();
  feature_options o;
  o.symmetry_threshold_deg = -1;
  auto r = extract_features(m, o);
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().code, error_code::value);
  m.num_frames = 3;
  m.values.resize(3 * m.skeleton.num_channels());
  auto r2 = extract_features(m);
  ASSERT_FALSE(r2);
  EXPECT_EQ(r2.error().code, error_code::missing);
}

TEST(extract_features, perfume_take_has_plausible_signals) {
  DANCECUT_REQUIRE_SHARED(path, "perfume/aachan.bvh");
  auto m = read_bvh_file(path);
  ASSERT_TRUE(m) << m.error().describe();
  auto r = extract_features(*m);
  ASSERT_TRUE(r) << r.error().describe();
  const feature_set& f = *r;
  EXPECT_EQ(f.first_frame, 1u);
  // Still until ~2.5 s: few landings there; dancing after: many of each foot.
  std::size_t early = 0;
  for (std::size_t l : f.left_foot.landings) early += l < 100 ? 1 : 0;
  EXPECT_LE(early, 1u);
  EXPECT_GT(f.left_foot.landings.size(), 30u);
  EXPECT_GT(f.right_foot.landings.size(), 30u);
  EXPECT_GT(f.symmetry_switches.size(), 10u);
  EXPECT_GT(f.effort_minima.size(), 50u);
}

}  // namespace
}  // namespace dancecut
