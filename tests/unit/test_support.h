// Helpers shared by the unit tests.
#pragma once

#include <filesystem>
#include <string>

#include <gtest/gtest.h>

namespace dancecut::testing {

// Path of a file under ../shared/data, or empty if the shared data is absent.
inline std::filesystem::path shared_data(const std::string& relative) {
  std::filesystem::path p = std::filesystem::path(DANCECUT_SHARED_DATA_DIR) / relative;
  return std::filesystem::exists(p) ? p : std::filesystem::path{};
}

// Path of a file under tests/unit/data (the hand-written fixtures).
inline std::filesystem::path test_data(const std::string& relative) {
  return std::filesystem::path(DANCECUT_TEST_DATA_DIR) / relative;
}

}  // namespace dancecut::testing

// Skips the current test, with a message, when a shared data file is absent.
#define DANCECUT_REQUIRE_SHARED(var, relative)                                               \
  const std::filesystem::path var = ::dancecut::testing::shared_data(relative);             \
  if (var.empty()) {                                                                         \
    GTEST_SKIP() << "shared data " << (relative) << " not found under " DANCECUT_SHARED_DATA_DIR \
                 << " (the ../shared folder is absent on this machine); skipping";           \
  }
