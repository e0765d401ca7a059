// The Perfume-like skeleton (perfume_skeleton.h): 23 joints and 5 End Sites, 72 channels in the
// Perfume layout, and, where the shared Perfume takes are at hand, the very hierarchy of aachan.bvh
// (names, parents, channels and offsets).
#include "dancecut/synth/perfume_skeleton.h"

#include <gtest/gtest.h>

#include "dancecut/bvh/reader.h"
#include "test_support.h"

namespace dancecut {
namespace {

TEST(perfume_like_skeleton, has_the_perfume_layout) {
  const skeleton s = perfume_like_skeleton();
  EXPECT_EQ(s.num_points(), 28u);
  EXPECT_EQ(s.num_joints(), 23u);
  EXPECT_EQ(s.num_channels(), 72u);  // 6 on the root, 3 on each of the other 22 joints
  EXPECT_EQ(s.parents[0], -1);
  ASSERT_EQ(s.channel_count[0], 6u);
  EXPECT_EQ(s.channels[3], channel::y_rotation);  // root: X Y Z position, then Y X Z rotation
  EXPECT_EQ(s.channels[4], channel::x_rotation);
  EXPECT_EQ(s.channels[5], channel::z_rotation);
  for (std::size_t i = 1; i < s.num_points(); ++i) {
    EXPECT_LT(s.parents[i], static_cast<int>(i));  // depth-first
    EXPECT_EQ(s.channel_count[i], s.end_site[i] ? 0u : 3u) << s.names[i];
  }
  EXPECT_GE(s.find("LeftElbow"), 0);
  EXPECT_GE(s.find("RightToe"), 0);
}

TEST(perfume_like_skeleton, is_the_hierarchy_of_the_shared_takes) {
  DANCECUT_REQUIRE_SHARED(path, "perfume/aachan.bvh");
  auto m = read_bvh_file(path);
  ASSERT_TRUE(m) << m.error().describe();
  const skeleton s = perfume_like_skeleton();
  const skeleton& p = m->skeleton;
  ASSERT_EQ(s.num_points(), p.num_points());
  for (std::size_t i = 0; i < s.num_points(); ++i) {
    EXPECT_EQ(s.names[i], p.names[i]);
    EXPECT_EQ(s.parents[i], p.parents[i]) << s.names[i];
    EXPECT_EQ(s.channel_count[i], p.channel_count[i]) << s.names[i];
    for (std::size_t a = 0; a < 3; ++a) EXPECT_NEAR(s.offsets[i][a], p.offsets[i][a], 1e-4) << s.names[i];
  }
  EXPECT_EQ(s.channels, p.channels);
}

}  // namespace
}  // namespace dancecut
