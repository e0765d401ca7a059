// core/content_hash.h: the XXH3 fingerprint of a take's bytes, and the FNV-1a one earlier versions
// wrote, still verified.
#include "dancecut/core/content_hash.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace dancecut {
namespace {

TEST(content_hash, matches_the_xxh3_reference_values) {
  // XXH3 64-bit, seed 0: "" is xxHash's published value; the others are what the reference
  // implementation's own tool prints (`printf a | xxhsum -H3 -`, xxHash 0.8.1).
  EXPECT_EQ(content_hash(""), "xxh3_64:2d06800538d394c2");
  EXPECT_EQ(content_hash("a"), "xxh3_64:e6c632b61e964e1f");
  EXPECT_EQ(content_hash("foobar"), "xxh3_64:d78fda63144c5c84");
}

TEST(content_hash, matches_the_fnv_reference_vectors) {
  // The published FNV-1a 64 test vectors (Fowler, Noll and Vo's test suite).
  EXPECT_EQ(content_hash("", hash_algorithm::fnv1a64), "fnv1a64:cbf29ce484222325");
  EXPECT_EQ(content_hash("a", hash_algorithm::fnv1a64), "fnv1a64:af63dc4c8601ec8c");
  EXPECT_EQ(content_hash("foobar", hash_algorithm::fnv1a64), "fnv1a64:85944171f73967e8");
}

TEST(content_hash, the_algorithm_is_read_from_the_name) {
  EXPECT_EQ(content_hash_algorithm("fnv1a64:af63dc4c8601ec8c"), hash_algorithm::fnv1a64);
  EXPECT_EQ(content_hash_algorithm("xxh3_64:e6c632b61e964e1f"), hash_algorithm::xxh3_64);
  EXPECT_EQ(content_hash_algorithm("af63dc4c8601ec8c"), hash_algorithm::xxh3_64);
  EXPECT_EQ(hash_algorithm_name(hash_algorithm::fnv1a64), "fnv1a64");
}

TEST(content_hash, digits_leave_out_the_algorithm_name) {
  EXPECT_EQ(content_hash_digits(content_hash("a")), "e6c632b61e964e1f");
  EXPECT_EQ(content_hash_digits("af63dc4c8601ec8c"), "af63dc4c8601ec8c");
}

TEST(content_hash, a_recorded_hash_of_either_algorithm_is_verified) {
  EXPECT_TRUE(content_hash_matches("xxh3_64:e6c632b61e964e1f", "a"));
  EXPECT_TRUE(content_hash_matches("fnv1a64:af63dc4c8601ec8c", "a"));
  EXPECT_FALSE(content_hash_matches("fnv1a64:af63dc4c8601ec8c", "b"));
  EXPECT_FALSE(content_hash_matches("xxh3_64:e6c632b61e964e1f", "b"));
  // A name this version does not know never matches.
  EXPECT_FALSE(content_hash_matches("sha256:e6c632b61e964e1f", "a"));
  // Digits alone (the library's column) match either algorithm's digits, and nothing else.
  EXPECT_TRUE(content_hash_matches("e6c632b61e964e1f", "a"));
  EXPECT_TRUE(content_hash_matches("af63dc4c8601ec8c", "a"));
  EXPECT_FALSE(content_hash_matches("af63dc4c8601ec8c", "ab"));
}

TEST(content_hash, a_file_hashes_as_its_bytes_across_read_buffers) {
  const auto p = std::filesystem::temp_directory_path() / ("dancecut_hash_" + std::to_string(::getpid()));
  // Longer than the 256 KiB read buffer, with a byte that differs past it.
  std::string bytes(600000, 'x');
  bytes[450001] = '\n';
  {
    std::ofstream out(p, std::ios::binary);
    out << bytes;
  }
  for (const hash_algorithm a : {hash_algorithm::xxh3_64, hash_algorithm::fnv1a64}) {
    const result<std::string> h = file_content_hash(p, a);
    ASSERT_TRUE(h);
    EXPECT_EQ(*h, content_hash(bytes, a));
    std::string changed = bytes;
    changed[450001] = 'y';
    EXPECT_NE(*h, content_hash(changed, a)) << "one changed byte changes the hash";
  }
  std::filesystem::remove(p);
  const result<std::string> missing = file_content_hash(p);
  ASSERT_FALSE(missing);
  EXPECT_EQ(missing.error().code, error_code::io);
  EXPECT_EQ(missing.error().file, p.string());
}

}  // namespace
}  // namespace dancecut
