// Time and frame conversions. Every conversion between seconds and frame indices in dancecut goes
// through these two functions, so there is exactly one rounding rule.
//
// Convention: frame f of a motion sampled every `frame_time_s` seconds is the pose at time
// f * frame_time_s; frame 0 is at t = 0. A motion of N frames therefore spans
// [0, (N - 1) * frame_time_s]: 2 frames at 40 fps are at 0 s and 0.025 s.
#pragma once

#include <cstdint>

namespace dancecut {

enum class rounding {
  nearest,  // the closest frame; an exact half rounds up (towards the later frame)
  floor,    // the last frame at or before the time
  ceil,     // the first frame at or after the time
};

// Frame index of time `time_s`. The quotient is snapped to the nearest integer first when it lies
// within 1e-9 frames of one, so 2.8 s / 0.025 s is frame 112 under every rule even though the
// floating-point quotient is 111.99999999999999; likewise a quotient within 1e-9 of a half is an
// exact half (0.0375 s / 0.025 s rounds to frame 2 under `nearest`). May be negative or past the
// end: callers clamp.
// Expects frame_time_s > 0.
std::int64_t frame_at(double time_s, double frame_time_s, rounding r = rounding::nearest);

// Time in seconds of frame `frame`.
double time_at(std::int64_t frame, double frame_time_s);

}  // namespace dancecut
