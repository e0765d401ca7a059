#include "dancecut/core/text.h"

#include <gtest/gtest.h>

namespace dancecut {
namespace {

TEST(ascii_lower, lowers_ascii_letters_only) {
  EXPECT_EQ(ascii_lower("LeftForeArm_01.BVH"), "leftforearm_01.bvh");
  EXPECT_EQ(ascii_lower(""), "");
  // UTF-8 bytes (MMD's "左ひじ") and punctuation are kept as they are.
  const std::string mmd = "\xe5\xb7\xa6\xe3\x81\xb2\xe3\x81\x98";
  EXPECT_EQ(ascii_lower(mmd + "X"), mmd + "x");
  EXPECT_EQ(ascii_lower("[@Z`{"), "[@z`{");
}

}  // namespace
}  // namespace dancecut
