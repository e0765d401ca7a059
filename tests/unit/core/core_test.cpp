// core: the time <-> frame rounding rules, error descriptions, result<T>, atomic file writes.
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <unistd.h>

#include <gtest/gtest.h>

#include "dancecut/core/atomic_file.h"
#include "dancecut/core/error.h"
#include "dancecut/core/time.h"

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
