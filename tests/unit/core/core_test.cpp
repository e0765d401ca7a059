// core: the time <-> frame rounding rules, error descriptions, result<T>, atomic file writes.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <random>
#include <vector>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <unistd.h>

#include <gtest/gtest.h>

#include "dancecut/core/atomic_file.h"
#include "dancecut/core/error.h"
#include "dancecut/core/time.h"
#include "dancecut/core/trig.h"

namespace dancecut {
namespace {

TEST(Time, FrameZeroIsTimeZero) {
  EXPECT_EQ(frame_at(0.0, 0.025), 0);
  EXPECT_EQ(time_at(0, 0.025), 0.0);
  // 2 frames at 40 fps are at 0 s and 0.025 s.
  EXPECT_DOUBLE_EQ(time_at(1, 0.025), 0.025);
  EXPECT_EQ(frame_at(0.025, 0.025), 1);
}

TEST(Time, QuotientsNextToAWholeFrameSnap) {
  // 2.8 / 0.025 is 111.99999999999999 in doubles; it is frame 112 under every rule.
  ASSERT_LT(2.8 / 0.025, 112.0);
  for (rounding r : {rounding::nearest, rounding::floor, rounding::ceil}) {
    EXPECT_EQ(frame_at(2.8, 0.025, r), 112);
    EXPECT_EQ(frame_at(time_at(112, 0.025), 0.025, r), 112);
    EXPECT_EQ(frame_at(1e-12, 0.025, r), 0);     // 4e-11 frames from 0
    EXPECT_EQ(frame_at(-1e-12, 0.025, r), 0);
  }
  // Every frame of an hour at 120 fps maps back to itself.
  const double ft = 1.0 / 120.0;
  for (std::int64_t f = 0; f < 432000; f += 997) {
    for (rounding r : {rounding::nearest, rounding::floor, rounding::ceil}) ASSERT_EQ(frame_at(time_at(f, ft), ft, r), f);
  }
  // Perfume's 0.025 and CMU's .0083333 frame times.
  EXPECT_EQ(frame_at(32.5, 0.025, rounding::floor), 1300);
  EXPECT_EQ(frame_at(time_at(1123, 0.0083333), 0.0083333, rounding::ceil), 1123);
}

TEST(Time, RoundingRules) {
  const double ft = 0.025;
  // Exactly half way (0.0125 / 0.025 = 0.5 exactly): nearest goes to the later frame.
  EXPECT_EQ(frame_at(0.0125, ft, rounding::nearest), 1);
  EXPECT_EQ(frame_at(0.0125, ft, rounding::floor), 0);
  EXPECT_EQ(frame_at(0.0125, ft, rounding::ceil), 1);
  EXPECT_EQ(frame_at(0.0375, ft, rounding::nearest), 2);  // 1.5 -> 2
  // Off the half.
  EXPECT_EQ(frame_at(0.03, ft, rounding::nearest), 1);    // 1.2
  EXPECT_EQ(frame_at(0.03, ft, rounding::floor), 1);
  EXPECT_EQ(frame_at(0.03, ft, rounding::ceil), 2);
  EXPECT_EQ(frame_at(0.045, ft, rounding::nearest), 2);   // 1.8
  EXPECT_EQ(frame_at(0.045, ft, rounding::floor), 1);
  // Negative times and times past the end are returned as is: callers clamp.
  EXPECT_EQ(frame_at(-0.03, ft, rounding::floor), -2);
  EXPECT_EQ(frame_at(-0.03, ft, rounding::ceil), -1);
  EXPECT_EQ(frame_at(-0.03, ft, rounding::nearest), -1);
  EXPECT_EQ(frame_at(-0.0125, ft, rounding::nearest), 0);  // -0.5 -> 0, towards the later frame
  EXPECT_EQ(frame_at(1e6, ft), 40000000);
  EXPECT_DOUBLE_EQ(time_at(-4, ft), -0.1);
}

TEST(Error, DescribeLeavesOutUnknownParts) {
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

TEST(Error, ResultHoldsAValueOrAnError) {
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

class AtomicFile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() / ("dancecut_core_test_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::size_t files() const {
    std::size_t n = 0;
    for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir_)) ++n;
    return n;
  }
  static std::string read(const std::filesystem::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
  }
  std::filesystem::path dir_;
};

TEST_F(AtomicFile, WritesAndReplaces) {
  const auto p = dir_ / "out.txt";
  ASSERT_TRUE(write_file_atomically(p, "first"));
  EXPECT_EQ(read(p), "first");
  ASSERT_TRUE(write_file_atomically(p, std::string_view("second, longer")));
  EXPECT_EQ(read(p), "second, longer");
  EXPECT_EQ(files(), 1u);
}

TEST_F(AtomicFile, AFailedWriteLeavesTheOldFileAndNoTemporary) {
  const auto p = dir_ / "out.txt";
  ASSERT_TRUE(write_file_atomically(p, "kept"));
  auto st = write_file_atomically(p, [](std::ostream& out) -> status {
    out << "half of it";
    return make_error(error_code::value, "gave up half way");
  });
  ASSERT_FALSE(st);
  EXPECT_EQ(st.error().message, "gave up half way");
  EXPECT_EQ(st.error().file, p.string());
  EXPECT_EQ(read(p), "kept");
  EXPECT_EQ(files(), 1u);
  // A failure before anything existed leaves nothing.
  const auto q = dir_ / "new.txt";
  st = write_file_atomically(q, [](std::ostream&) -> status { return make_error(error_code::value, "no"); });
  ASSERT_FALSE(st);
  EXPECT_FALSE(std::filesystem::exists(q));
  EXPECT_EQ(files(), 1u);
}

TEST_F(AtomicFile, MissingFolderIsAnIoError) {
  const auto p = dir_ / "missing" / "out.txt";
  auto st = write_file_atomically(p, "x");
  ASSERT_FALSE(st);
  EXPECT_EQ(st.error().code, error_code::io);
  EXPECT_EQ(st.error().file, p.string());
  EXPECT_NE(st.error().message.find("folder"), std::string::npos) << st.error().message;
}

TEST_F(AtomicFile, TargetIsAFolder) {
  const auto p = dir_ / "sub";
  std::filesystem::create_directories(p / "inner");
  auto st = write_file_atomically(p, "x");
  ASSERT_FALSE(st);
  EXPECT_EQ(st.error().code, error_code::io);
  EXPECT_TRUE(std::filesystem::is_directory(p));
  EXPECT_EQ(files(), 1u) << "no temporary file left beside it";
}

}  // namespace
}  // namespace dancecut

namespace {

// Distance in units of the last place of the reference (at least the ulp of 1e-300).
double ulps(double got, double want) {
  const double ulp = std::max(std::abs(std::nextafter(want, 2.0 * want + 1.0) - want), 1e-300);
  return std::abs(got - want) / ulp;
}

}  // namespace

TEST(trig, sincos_deg_is_within_two_ulps_of_libm_and_exact_on_quarter_turns) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-720.0, 720.0);
  double worst = 0.0;
  for (int k = 0; k < 200000; ++k) {
    const double deg = k < 100000 ? u(rng) : u(rng) * 1e-6;  // also tiny angles
    const dancecut::sin_cos sc = dancecut::sincos_deg(deg);
    // long double libm as the reference: its radian conversion adds no error at this scale.
    const long double rad = static_cast<long double>(deg) * (std::numbers::pi_v<long double> / 180.0L);
    const double want_s = static_cast<double>(std::sin(rad));
    const double want_c = static_cast<double>(std::cos(rad));
    // Near a zero of sin or cos, compare absolutely (1 ulp of 1 scaled by the argument's rounding).
    const double es = std::abs(want_s) < 1e-3 ? std::abs(sc.sin - want_s) / 1.2e-16 : ulps(sc.sin, want_s);
    const double ec = std::abs(want_c) < 1e-3 ? std::abs(sc.cos - want_c) / 1.2e-16 : ulps(sc.cos, want_c);
    worst = std::max({worst, es, ec});
  }
  EXPECT_LT(worst, 2.5);
  for (int q = -12; q <= 12; ++q) {
    const dancecut::sin_cos sc = dancecut::sincos_deg(90.0 * q);
    const int m = ((q % 4) + 4) % 4;
    EXPECT_EQ(sc.sin, m == 1 ? 1.0 : m == 3 ? -1.0 : 0.0) << q;
    EXPECT_EQ(sc.cos, m == 0 ? 1.0 : m == 2 ? -1.0 : 0.0) << q;
  }
  // Past the exact reduction, libm takes over; NaN stays NaN.
  const dancecut::sin_cos big = dancecut::sincos_deg(1e20);
  EXPECT_NEAR(big.sin * big.sin + big.cos * big.cos, 1.0, 1e-12);
  EXPECT_TRUE(std::isnan(dancecut::sincos_deg(std::numeric_limits<double>::quiet_NaN()).sin));
}

TEST(trig, sincos_half_deg_batch_agrees_with_the_scalar_function) {
  // The batch (vectorised, maybe with FMA) against the scalar inline one: rounding only.
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-400.0, 400.0);
  for (std::size_t n : {0u, 1u, 3u, 7u, 8u, 72u, 1001u}) {
    std::vector<double> deg(n), s(n), c(n);
    for (double& d : deg) d = u(rng);
    if (n > 5) {
      deg[1] = 1e30;  // through libm
      deg[2] = std::numeric_limits<double>::quiet_NaN();
      deg[3] = 0.0;
      deg[4] = 180.0;
    }
    dancecut::sincos_half_deg(deg, s, c);
    for (std::size_t i = 0; i < n; ++i) {
      const dancecut::sin_cos want = dancecut::sincos_deg(0.5 * deg[i]);
      if (std::isnan(deg[i])) {
        EXPECT_TRUE(std::isnan(s[i]) && std::isnan(c[i]));
        continue;
      }
      EXPECT_NEAR(s[i], want.sin, 4e-16) << "n " << n << " i " << i << " deg " << deg[i];
      EXPECT_NEAR(c[i], want.cos, 4e-16) << "n " << n << " i " << i << " deg " << deg[i];
    }
    if (n > 5) {
      EXPECT_EQ(s[3], 0.0);
      EXPECT_EQ(c[3], 1.0);
      EXPECT_EQ(s[4], 1.0);  // sin 90 exactly
      EXPECT_EQ(c[4], 0.0);
    }
  }
}
