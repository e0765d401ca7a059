// core/content_hash.h: the 64-bit FNV-1a fingerprint of a take's bytes.
#include "dancecut/core/content_hash.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace dancecut {
namespace {

TEST(content_hash, matches_the_fnv_reference_vectors) {
  // The published FNV-1a 64 test vectors (Fowler, Noll and Vo's test suite).
  EXPECT_EQ(content_hash(""), "fnv1a64:cbf29ce484222325");
  EXPECT_EQ(content_hash("a"), "fnv1a64:af63dc4c8601ec8c");
  EXPECT_EQ(content_hash("foobar"), "fnv1a64:85944171f73967e8");
}

TEST(content_hash, digits_leave_out_the_algorithm_name) {
  EXPECT_EQ(content_hash_digits(content_hash("a")), "af63dc4c8601ec8c");
  EXPECT_EQ(content_hash_digits("af63dc4c8601ec8c"), "af63dc4c8601ec8c");
}

TEST(content_hash, a_file_hashes_as_its_bytes_across_read_buffers) {
  const auto p = std::filesystem::temp_directory_path() / ("dancecut_hash_" + std::to_string(::getpid()));
  // Longer than the 64 KiB read buffer, with a byte that differs past it.
  std::string bytes(200000, 'x');
  bytes[150001] = '\n';
  {
    std::ofstream out(p, std::ios::binary);
    out << bytes;
  }
  const result<std::string> h = file_content_hash(p);
  ASSERT_TRUE(h);
  EXPECT_EQ(*h, content_hash(bytes));
  bytes[150001] = 'y';
  EXPECT_NE(*h, content_hash(bytes)) << "one changed byte changes the hash";
  std::filesystem::remove(p);
  const result<std::string> missing = file_content_hash(p);
  ASSERT_FALSE(missing);
  EXPECT_EQ(missing.error().code, error_code::io);
  EXPECT_EQ(missing.error().file, p.string());
}

}  // namespace
}  // namespace dancecut
