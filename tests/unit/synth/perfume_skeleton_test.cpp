// The Perfume-like skeleton (perfume_skeleton.h): 23 joints and 5 End Sites, 72 channels in the
// Perfume layout and order, and, where the shared Perfume takes are at hand, the very hierarchy of
// aachan.bvh (names, parents, channels and offsets).
#include "dancecut/synth/perfume_skeleton.h"

#include <gtest/gtest.h>

#include "dancecut/bvh/reader.h"
#include "test_support.h"

namespace dancecut {
namespace {

TEST(perfume_skeleton, layout_like_the_perfume_files) {
  const skeleton s = perfume_like_skeleton();
  EXPECT_EQ(s.num_points(), 28u);
  EXPECT_EQ(s.num_joints(), 23u);
  EXPECT_EQ(s.num_channels(), 6u + 22u * 3u);
  const char* order[] = {"Hips",       "Chest",      "Chest2",         "Chest3",      "Chest4",
                         "Neck",       "Head",       "Head_End",       "RightCollar", "RightShoulder",
                         "RightElbow", "RightWrist", "RightWrist_End", "LeftCollar",  "LeftShoulder",
                         "LeftElbow",  "LeftWrist",  "LeftWrist_End",  "RightHip",    "RightKnee",
                         "RightAnkle", "RightToe",   "RightToe_End",   "LeftHip",     "LeftKnee",
                         "LeftAnkle",  "LeftToe",    "LeftToe_End"};
  for (std::size_t i = 0; i < 28; ++i) EXPECT_EQ(s.names[i], order[i]) << i;
  EXPECT_EQ(s.channels[0], channel::x_position);
  EXPECT_EQ(s.channels[3], channel::y_rotation);
  EXPECT_EQ(s.channels[4], channel::x_rotation);
  EXPECT_EQ(s.channels[5], channel::z_rotation);
  EXPECT_EQ(s.parents[static_cast<std::size_t>(s.find("RightCollar"))], s.find("Chest4"));
  EXPECT_DOUBLE_EQ(s.offsets[static_cast<std::size_t>(s.find("LeftElbow"))][0], 26.359998);
}

TEST(perfume_skeleton, same_hierarchy_as_aachan) {
  DANCECUT_REQUIRE_SHARED(path, "perfume/aachan.bvh");
  const auto m = read_bvh_file(path);
  ASSERT_TRUE(m) << m.error().describe();
  const skeleton s = perfume_like_skeleton();
  ASSERT_EQ(m->skeleton.num_points(), s.num_points());
  for (std::size_t i = 0; i < s.num_points(); ++i) {
    EXPECT_EQ(m->skeleton.names[i], s.names[i]);
    EXPECT_EQ(m->skeleton.parents[i], s.parents[i]);
    for (int a = 0; a < 3; ++a)
      EXPECT_NEAR(m->skeleton.offsets[i][static_cast<std::size_t>(a)],
                  s.offsets[i][static_cast<std::size_t>(a)], 1e-6);
  }
  EXPECT_EQ(m->skeleton.channels, s.channels);
}

}  // namespace
}  // namespace dancecut
