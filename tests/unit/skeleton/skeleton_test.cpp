// The skeleton arrays (skeleton.h): points are appended in depth-first order with their channels
// laid out in file order; names, depths and joint counts are what the hierarchy says; channel
// names are BVH's.
#include "dancecut/skeleton/skeleton.h"

#include <gtest/gtest.h>

namespace dancecut {
namespace {

skeleton three_points() {
  skeleton s;
  const std::vector<channel> root = {channel::x_position, channel::y_position, channel::z_position,
                                     channel::z_rotation, channel::x_rotation, channel::y_rotation};
  EXPECT_EQ(s.add_point("Hips", -1, {0, 90, 0}, false, root), 0);
  EXPECT_EQ(s.add_point("Spine", 0, {0, 10, 0}, false, {channel::y_rotation}), 1);
  EXPECT_EQ(s.add_point("Spine_End", 1, {0, 5, 0}, true, {}), 2);
  return s;
}

TEST(skeleton, points_and_channels_in_file_order) {
  const skeleton s = three_points();
  EXPECT_EQ(s.num_points(), 3u);
  EXPECT_EQ(s.num_joints(), 2u);  // the End Site is a point, not a joint
  EXPECT_EQ(s.num_channels(), 7u);
  EXPECT_EQ(s.channel_begin[1], 6u);
  EXPECT_EQ(s.channel_count[1], 1u);
  EXPECT_EQ(s.channel_count[2], 0u);
  EXPECT_EQ(s.channels[6], channel::y_rotation);
  EXPECT_EQ(s.parents[2], 1);
  EXPECT_EQ(s.end_site[2], 1u);
  EXPECT_DOUBLE_EQ(s.offsets[1][1], 10.0);
  EXPECT_EQ(s.find("Spine"), 1);
  EXPECT_EQ(s.find("spine"), -1);  // exact match only
  EXPECT_EQ(s.depth(0), 0);
  EXPECT_EQ(s.depth(2), 2);
}

TEST(skeleton, channel_names_axes_and_kinds) {
  EXPECT_EQ(channel_name(channel::x_position), "Xposition");
  EXPECT_EQ(channel_name(channel::z_rotation), "Zrotation");
  EXPECT_FALSE(is_rotation(channel::z_position));
  EXPECT_TRUE(is_rotation(channel::x_rotation));
  EXPECT_EQ(channel_axis(channel::y_position), 1);
  EXPECT_EQ(channel_axis(channel::z_rotation), 2);
}

}  // namespace
}  // namespace dancecut
