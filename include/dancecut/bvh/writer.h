// Writing motions as BVH text.
//
// Every value is written in its shortest round-trip form (std::to_chars), so reading what was
// written reproduces every value exactly, with the hierarchy, names, channel orders and frame time.
#pragma once

#include <cstddef>
#include <filesystem>
#include <ostream>
#include <string>

#include "dancecut/core/error.h"
#include "dancecut/skeleton/motion.h"

namespace dancecut {

// Frames [begin, end) of a motion.
struct frame_range {
  std::size_t begin = 0;
  std::size_t end = 0;
};

// Writes frames [range.begin, range.end) of `m`. Fails with error_code::range when the range is
// empty-reversed or goes past the motion's end.
status write_bvh(std::ostream& out, const motion& m, frame_range range);
// Writes every frame.
status write_bvh(std::ostream& out, const motion& m);
// The BVH text of frames [range.begin, range.end).
result<std::string> to_bvh_string(const motion& m, frame_range range);
// Writes a file atomically (a temporary file renamed into place): no half-written file is left.
status write_bvh_file(const std::filesystem::path& path, const motion& m, frame_range range);

}  // namespace dancecut
