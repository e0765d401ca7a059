#include "dancecut/core/time.h"

#include <cassert>
#include <cmath>

namespace dancecut {

std::int64_t frame_at(double time_s, double frame_time_s, rounding r) {
  assert(frame_time_s > 0.0);
  const double q = time_s / frame_time_s;
  const double nearest = std::floor(q + 0.5);
  if (std::abs(q - nearest) < 1e-9) return static_cast<std::int64_t>(nearest);
  // Within 1e-9 of a half counts as the exact half (0.0375 s / 0.025 s is 1.4999999999999998):
  // nearest then goes to the later frame, as it does for an exact half.
  const double below = std::floor(q);
  const bool half = std::abs(q - (below + 0.5)) < 1e-9;
  switch (r) {
    case rounding::nearest: return static_cast<std::int64_t>(half ? below + 1.0 : nearest);
    case rounding::floor: return static_cast<std::int64_t>(std::floor(q));
    case rounding::ceil: return static_cast<std::int64_t>(std::ceil(q));
  }
  return static_cast<std::int64_t>(nearest);
}

double time_at(std::int64_t frame, double frame_time_s) {
  return static_cast<double>(frame) * frame_time_s;
}

}  // namespace dancecut
