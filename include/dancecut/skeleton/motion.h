// A motion: a skeleton and its frames, held as one contiguous frames x channels array.
#pragma once

#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "dancecut/skeleton/skeleton.h"

namespace dancecut {

// Frames are stored as double, row-major (frame f, channel c at values[f * num_channels + c]),
// in the file's own units: positions as written, rotations in degrees. Double (not float) keeps
// every value the file wrote with up to 15 significant digits exactly, so a read-write round trip
// and a trimmed clip reproduce the input numbers; Perfume writes 9 significant digits, which float
// would round. Degrees are converted to radians once, when forward kinematics builds rotations.
struct motion {
  dancecut::skeleton skeleton;
  double frame_time_s = 0.0;   // seconds per frame (BVH "Frame Time")
  std::size_t num_frames = 0;
  std::vector<double> values;  // num_frames * skeleton.num_channels()
  std::string source;          // where it came from (a path), for messages

  double fps() const { return frame_time_s > 0.0 ? 1.0 / frame_time_s : 0.0; }
  double duration_s() const { return num_frames > 0 ? static_cast<double>(num_frames - 1) * frame_time_s : 0.0; }
  std::span<const double> frame(std::size_t f) const {
    const std::size_t n = skeleton.num_channels();
    return {values.data() + f * n, n};
  }
  std::span<double> frame(std::size_t f) {
    const std::size_t n = skeleton.num_channels();
    return {values.data() + f * n, n};
  }
};

}  // namespace dancecut
