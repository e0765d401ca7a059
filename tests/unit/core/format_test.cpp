// core/format.h: the one double -> text function family. Every text must be complete, bounded and
// read back as the number (to the asked precision), whatever the value; not-finite values follow
// the policy asked for.
#include <gtest/gtest.h>

#include <charconv>
#include <cmath>
#include <cstring>
#include <limits>
#include <string>

#include "dancecut/core/format.h"

namespace dancecut {
namespace {

double read_back(const std::string& s) {
  double v = 0.0;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  EXPECT_EQ(r.ec, std::errc{}) << s;
  EXPECT_EQ(r.ptr, s.data() + s.size()) << "trailing characters in '" << s << "'";
  return v;
}

bool printable(const std::string& s) {
  for (char c : s)
    if (c < 0x20 || c > 0x7e) return false;
  return true;
}

TEST(format, shortest_round_trips) {
  for (double v : {0.0, 0.1, -0.1, 1.0 / 3.0, 1e70, -1e300, 5e-324, 1.7976931348623157e308, 12345.678}) {
    const std::string s = format_number(v);
    EXPECT_EQ(read_back(s), v) << s;
    EXPECT_LE(s.size(), k_max_number_chars);
  }
  EXPECT_EQ(format_number(0.1), "0.1");
  EXPECT_EQ(format_number(1e70), "1e+70");
}

TEST(format, fixed_rounds_and_never_runs_long) {
  EXPECT_EQ(format_fixed(12.34, 3), "12.340");
  EXPECT_EQ(format_fixed(2.5, 0), "2");  // round half to even, as printf
  EXPECT_EQ(format_fixed(-0.0001, 3), "0.000");
  EXPECT_EQ(format_fixed(-1.25, 1), "-1.2");
  // The case of issue 10 item 1: values whose fixed text is longer than the old 64-byte buffer.
  for (double v : {1e70, -1e70, 1e300, -1.7976931348623157e308, 999999999999999.9}) {
    for (int d : {0, 3, 4, 6, 17, 40, -5}) {
      const std::string s = format_fixed(v, d);
      EXPECT_LE(s.size(), k_max_number_chars) << s;
      EXPECT_TRUE(printable(s)) << s;
      EXPECT_NEAR(read_back(s), v, std::abs(v) * 1e-15) << s;
    }
  }
  EXPECT_EQ(format_fixed(1e300, 4), "1e+300");
}

TEST(format, significant_is_printf_g) {
  EXPECT_EQ(format_significant(0.25, 6), "0.25");
  EXPECT_EQ(format_significant(15000000.0, 6), "1.5e+07");
  EXPECT_EQ(format_significant(1.0 / 3.0, 3), "0.333");
  EXPECT_LE(format_significant(-1.7976931348623157e308, 99).size(), k_max_number_chars);
}

TEST(format, non_finite_policy_is_explicit) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(format_number(nan), "nan");
  EXPECT_EQ(format_number(-inf), "-inf");
  EXPECT_EQ(format_fixed(inf, 3), "inf");
  EXPECT_EQ(format_number(nan, non_finite::empty), "");
  EXPECT_EQ(format_fixed(-inf, 3, non_finite::empty), "");
  std::string cell = "a,";
  append_fixed(cell, nan, 4, non_finite::empty);
  EXPECT_EQ(cell, "a,");
  append_number(cell, inf);
  EXPECT_EQ(cell, "a,inf");
}

}  // namespace
}  // namespace dancecut
