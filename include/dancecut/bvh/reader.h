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
// too many values (which row, how many), NaN or Inf, an empty file, binary data, and values outside
// the limits below (docs/bvh_format.md, "Limits"): every size the analysis later allocates from is
// bounded here, so a file cannot make dancecut allocate gigabytes or run for hours.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string_view>

#include "dancecut/core/error.h"
#include "dancecut/skeleton/motion.h"

namespace dancecut {

// The limits a BVH file must stay within (each refusal names the limit and the line).
//
// Frame Time: 1/2000 s to 2 s (2000 fps to 0.5 fps). The fastest optical systems capture at up to
// 2000 Hz at reduced resolution (Vicon Vantage, OptiTrack Prime: 1000 Hz at full resolution);
// dance and animation files are 24 to 240 fps. At the slow end, 0.5 fps is already a key pose
// every two seconds: no dance motion is left to analyse below it. Outside this range the value is
// a unit mistake (milliseconds written as seconds: 33.3) or a broken writer (1e-9, 1e300); the
// analysis sizes its windows in frames from seconds (a 0.1 s smoothing at 1e-9 s per frame is a
// 1e8-frame kernel), which is why the range is refused where it is read.
inline constexpr double k_bvh_min_frame_time_s = 1.0 / 2000.0;
inline constexpr double k_bvh_max_frame_time_s = 2.0;
// Joint names: at most 1024 bytes (real names are under 64: "mixamorig:LeftHandThumb1").
inline constexpr std::size_t k_bvh_max_name_bytes = 1024;
// Points (joints + End Sites): at most 100,000 (real skeletons have 20 to 300; a 10,000-deep
// chain still reads).
inline constexpr std::size_t k_bvh_max_points = 100000;
// Values (frames x channels): at most 2^30 (8 GiB of doubles; a 60-minute take at 120 fps with 300
// channels is 1.3e8). Independently, the reader never allocates more rows than the text can hold.
inline constexpr std::size_t k_bvh_max_values = std::size_t{1} << 30;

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
