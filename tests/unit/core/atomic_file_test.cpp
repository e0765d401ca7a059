// core/atomic_file.h: whole-file writes that replace the old file or leave it as it was.
#include "dancecut/core/atomic_file.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "dancecut/core/error.h"

namespace dancecut {
namespace {

class atomic_file : public ::testing::Test {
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

TEST_F(atomic_file, writes_and_replaces) {
  const auto p = dir_ / "out.txt";
  ASSERT_TRUE(write_file_atomically(p, "first"));
  EXPECT_EQ(read(p), "first");
  ASSERT_TRUE(write_file_atomically(p, std::string_view("second, longer")));
  EXPECT_EQ(read(p), "second, longer");
  EXPECT_EQ(files(), 1u);
}

TEST_F(atomic_file, a_failed_write_leaves_the_old_file_and_no_temporary) {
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

TEST_F(atomic_file, missing_folder_is_an_io_error) {
  const auto p = dir_ / "missing" / "out.txt";
  auto st = write_file_atomically(p, "x");
  ASSERT_FALSE(st);
  EXPECT_EQ(st.error().code, error_code::io);
  EXPECT_EQ(st.error().file, p.string());
  EXPECT_NE(st.error().message.find("folder"), std::string::npos) << st.error().message;
}

TEST_F(atomic_file, target_is_a_folder) {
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
