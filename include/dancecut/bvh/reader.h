// Reading BVH motion capture files.
//
// Accepts what real files contain: ROOT, JOINT and End Site in any letter case, several ROOTs,
// 0 to 6 channels per joint in any order (position channels on any joint), mixed rotation orders,
// any float syntax (exponents, a leading '+', ".5"), CRLF, a UTF-8 BOM, tabs, blank and trailing
// lines, and joint names with ':' or spaces ("mixamorig:Hips"). A valid hierarchy with 0 frames
// reads fine; analyses refuse it later.
//
// Rejects, with file:line:column, what was found and what was expected: truncated hierarchy,
// unbalanced braces, unknown channel names, a CHANNELS count that does not match its names, a
// Frames count that differs from the rows present (both numbers are said), a row with too few or
// too many values (which row, how many), NaN or Inf, a Frame Time <= 0, an empty file, binary data.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string_view>

#include "dancecut/core/error.h"
#include "dancecut/skeleton/motion.h"

namespace dancecut {

struct bvh_read_options {
  // Threads for the MOTION block: 0 picks one per core for blocks of at least
  // `parallel_min_bytes`, else 1. Values are identical whatever the thread count.
  unsigned threads = 0;
  std::size_t parallel_min_bytes = std::size_t{4} << 20;
};

// Parses BVH text. `source` names the input in error messages and in motion::source.
result<motion> parse_bvh(std::string_view text, std::string_view source = "<memory>",
                         const bvh_read_options& options = {});

// Reads and parses a BVH file.
result<motion> read_bvh_file(const std::filesystem::path& path, const bvh_read_options& options = {});

}  // namespace dancecut
