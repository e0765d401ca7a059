// The motion array (motion.h): a frame is a view into the one values array; the rate and the
// duration follow the frame time.
#include "dancecut/skeleton/motion.h"

#include <gtest/gtest.h>

#include <utility>

namespace dancecut {
namespace {

TEST(motion, frames_are_views_of_the_values) {
  motion m;
  const std::vector<channel> root = {channel::x_position, channel::y_position, channel::z_position,
                                     channel::z_rotation, channel::x_rotation, channel::y_rotation};
  m.skeleton.add_point("Hips", -1, {0, 90, 0}, false, root);
  m.skeleton.add_point("Spine", 0, {0, 10, 0}, false, {channel::y_rotation});
  m.frame_time_s = 0.025;
  m.num_frames = 3;
  m.values.resize(3 * 7);
  for (std::size_t i = 0; i < m.values.size(); ++i) m.values[i] = static_cast<double>(i);
  EXPECT_DOUBLE_EQ(m.fps(), 40.0);
  EXPECT_DOUBLE_EQ(m.duration_s(), 0.05);  // from the first frame to the last
  const std::span<const double> f1 = std::as_const(m).frame(1);
  ASSERT_EQ(f1.size(), 7u);
  EXPECT_DOUBLE_EQ(f1[0], 7.0);
  m.frame(2)[6] = -1.0;
  EXPECT_DOUBLE_EQ(m.values[20], -1.0);
  motion empty;
  EXPECT_DOUBLE_EQ(empty.fps(), 0.0);
  EXPECT_DOUBLE_EQ(empty.duration_s(), 0.0);
}

}  // namespace
}  // namespace dancecut
