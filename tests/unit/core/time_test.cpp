// core/time.h: the time <-> frame rounding rules.
#include "dancecut/core/time.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>

namespace dancecut {
namespace {

TEST(time, frame_zero_is_time_zero) {
  EXPECT_EQ(frame_at(0.0, 0.025), 0);
  EXPECT_EQ(time_at(0, 0.025), 0.0);
  // 2 frames at 40 fps are at 0 s and 0.025 s.
  EXPECT_DOUBLE_EQ(time_at(1, 0.025), 0.025);
  EXPECT_EQ(frame_at(0.025, 0.025), 1);
}

TEST(time, quotients_next_to_a_whole_frame_snap) {
  // 2.8 / 0.025 is 111.99999999999999 in doubles; it is frame 112 under every rule.
  ASSERT_LT(2.8 / 0.025, 112.0);
  for (rounding r : {rounding::nearest, rounding::floor, rounding::ceil}) {
    EXPECT_EQ(frame_at(2.8, 0.025, r), 112);
    EXPECT_EQ(frame_at(time_at(112, 0.025), 0.025, r), 112);
    EXPECT_EQ(frame_at(1e-12, 0.025, r), 0);  // 4e-11 frames from 0
    EXPECT_EQ(frame_at(-1e-12, 0.025, r), 0);
  }
  // Every frame of an hour at 120 fps maps back to itself.
  const double ft = 1.0 / 120.0;
  for (std::int64_t f = 0; f < 432000; f += 997) {
    for (rounding r : {rounding::nearest, rounding::floor, rounding::ceil})
      ASSERT_EQ(frame_at(time_at(f, ft), ft, r), f);
  }
  // Perfume's 0.025 and CMU's .0083333 frame times.
  EXPECT_EQ(frame_at(32.5, 0.025, rounding::floor), 1300);
  EXPECT_EQ(frame_at(time_at(1123, 0.0083333), 0.0083333, rounding::ceil), 1123);
}

TEST(time, rounding_rules) {
  const double ft = 0.025;
  // Exactly half way (0.0125 / 0.025 = 0.5 exactly): nearest goes to the later frame.
  EXPECT_EQ(frame_at(0.0125, ft, rounding::nearest), 1);
  EXPECT_EQ(frame_at(0.0125, ft, rounding::floor), 0);
  EXPECT_EQ(frame_at(0.0125, ft, rounding::ceil), 1);
  EXPECT_EQ(frame_at(0.0375, ft, rounding::nearest), 2);  // 1.5 -> 2
  // Off the half.
  EXPECT_EQ(frame_at(0.03, ft, rounding::nearest), 1);  // 1.2
  EXPECT_EQ(frame_at(0.03, ft, rounding::floor), 1);
  EXPECT_EQ(frame_at(0.03, ft, rounding::ceil), 2);
  EXPECT_EQ(frame_at(0.045, ft, rounding::nearest), 2);  // 1.8
  EXPECT_EQ(frame_at(0.045, ft, rounding::floor), 1);
  // Negative times and times past the end are returned as is: callers clamp.
  EXPECT_EQ(frame_at(-0.03, ft, rounding::floor), -2);
  EXPECT_EQ(frame_at(-0.03, ft, rounding::ceil), -1);
  EXPECT_EQ(frame_at(-0.03, ft, rounding::nearest), -1);
  EXPECT_EQ(frame_at(-0.0125, ft, rounding::nearest), 0);  // -0.5 -> 0, towards the later frame
  EXPECT_EQ(frame_at(1e6, ft), 40000000);
  EXPECT_DOUBLE_EQ(time_at(-4, ft), -0.1);
}

}  // namespace
}  // namespace dancecut
