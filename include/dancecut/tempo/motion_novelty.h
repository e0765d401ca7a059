// Motion signals for tempo: novelty envelopes from forward kinematics and body roles, the still
// lead-in, and beat-synchronous pose features for the phrase phase.
//
// Channels (each highpassed, rectified, unit std; see docs/tempo.md):
//   "deceleration"  sum over end effectors of max(0, -d|v|/dt): the "hits" where a limb stops
//   "speed_minima"  max(0, local mean - mean joint speed): stops of the whole body (AIST++/FACT
//                   motion beats are velocity minima, google-research/mint calculate_beat_scores.py)
//   "weight_effort_minima"  same on the sum of joint angular speeds (Shiratori et al. 2006)
//   "foot_landing"  upward acceleration of an ankle while it is within 15 % of leg length of the floor
//   "hip_bounce"    max(0, local mean - hip height): the down of a groove
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "dancecut/core/error.h"
#include "dancecut/skeleton/body.h"
#include "dancecut/skeleton/motion.h"
#include "dancecut/tempo/novelty_envelope.h"

namespace dancecut {

struct motion_signal_options {
  double smooth_s = 0.05;      // Gaussian smoothing of positions before differencing, seconds (sigma)
  double highpass_s = 0.6;     // local-mean window of the envelopes, seconds
  double foot_floor_leg = 0.15;  // "near the floor": ankle within this many leg lengths of its low percentile
};

struct motion_signals {
  double frame_rate_hz = 0.0;
  std::size_t first_frame = 0;                // frame after a leading reference pose (0 if none)
  double height = 0.0;                        // body height, file units
  std::vector<double> body_speed_height_per_s;  // per frame from first_frame: mean point speed / height
  std::vector<novelty_envelope> channels;     // at the motion frame rate, start = time of first_frame
  std::vector<double> pose;                   // per frame: root-relative positions / height, row-major
  std::size_t pose_dim = 0;
  std::vector<std::string> notes;
};

// Computes the signals. Fails (error_code::missing) when hips, wrists or ankles cannot be found
// (the message says how to map them with --joints), (error_code::value) with fewer than 8 frames.
result<motion_signals> compute_motion_signals(const motion& m, const joint_mapping* mapping = nullptr,
                                              const motion_signal_options& options = {});

// End of the still lead-in: the first time from which the body speed stays above the threshold
// (fraction of its 90th percentile, capped at abs_height_per_s) for at least min_moving_s. Returns
// the time (capture seconds) and writes a confidence (0..1: how sharp the still/moving contrast is).
double find_dance_start(const motion_signals& s, double still_fraction, double abs_height_per_s,
                        double min_moving_s, double& confidence);

}  // namespace dancecut
