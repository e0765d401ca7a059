// core/error.h: error descriptions and result<T>.
#include "dancecut/core/error.h"

#include <gtest/gtest.h>

#include <string>
#include <utility>

namespace dancecut {
namespace {

TEST(error, describe_leaves_out_unknown_parts) {
  error e = make_error(error_code::syntax, "bad thing");
  EXPECT_EQ(e.describe(), "bad thing");
  e.file = "a.bvh";
  EXPECT_EQ(e.describe(), "a.bvh: bad thing");
  e.line = 12;
  EXPECT_EQ(e.describe(), "a.bvh:12: bad thing");
  e.column = 3;
  EXPECT_EQ(e.describe(), "a.bvh:12:3: bad thing");
  e.line = 0;
  EXPECT_EQ(e.describe(), "a.bvh: bad thing");  // a column without a line says nothing
}

TEST(error, result_holds_a_value_or_an_error) {
  result<int> ok = 5;
  ASSERT_TRUE(ok);
  EXPECT_EQ(*ok, 5);
  result<int> bad = make_error(error_code::range, "out");
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.error().code, error_code::range);
  error taken = std::move(bad).take_error();
  EXPECT_EQ(taken.message, "out");
  result<std::string> s = std::string("abc");
  EXPECT_EQ(s->size(), 3u);
  EXPECT_TRUE(ok_status());
}

}  // namespace
}  // namespace dancecut
