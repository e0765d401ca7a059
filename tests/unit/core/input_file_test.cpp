// core/input_file.h: inputs read whole, with a folder or a missing file said by name.
#include "dancecut/core/input_file.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace dancecut {
namespace {

class input_file : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() / ("dancecut_input_test_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override {
    forget_input_files();
    std::filesystem::remove_all(dir_);
  }
  std::filesystem::path dir_;
};

TEST_F(input_file, reads_the_whole_file_with_its_bytes) {
  const auto p = dir_ / "beats.txt";
  const std::string bytes = std::string("0.5\r\n1.0\n") + std::string(1, '\0') + "tail";
  {
    std::ofstream out(p, std::ios::binary);
    out << bytes;
  }
  const result<std::string> r = read_input_file(p, "a beat list");
  ASSERT_TRUE(r);
  EXPECT_EQ(*r, bytes) << "no newline translation, NUL bytes kept";
  EXPECT_TRUE(check_input_file(p, "a beat list"));
}

TEST_F(input_file, a_folder_as_an_input_is_said) {
  auto r = read_input_file(dir_, "a beat list");
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().code, error_code::io);
  EXPECT_EQ(r.error().file, dir_.string());
  EXPECT_EQ(r.error().message.rfind("is a folder, not a file; expected a beat list", 0), 0u)
      << r.error().message;
  auto s = check_input_file(dir_, "a sound file");
  ASSERT_FALSE(s);
  EXPECT_NE(s.error().message.find("is a folder"), std::string::npos);
  auto missing = read_input_file(dir_ / "nope.txt", "a beat list");
  ASSERT_FALSE(missing);
  EXPECT_NE(missing.error().message.find("No such file"), std::string::npos) << missing.error().message;
}

}  // namespace
}  // namespace dancecut
