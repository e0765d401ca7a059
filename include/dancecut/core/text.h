// Small text helpers shared by the readers (names, extensions, header words): ASCII only, so a
// joint name in UTF-8 (MMD's Japanese bones) keeps its bytes.
#pragma once

#include <string>
#include <string_view>

namespace dancecut {

// `s` with A-Z turned to a-z; every other byte unchanged (locale-independent).
std::string ascii_lower(std::string_view s);

}  // namespace dancecut
