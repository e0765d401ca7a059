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
#include <cstdint>
#include <string>
#include <string_view>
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
  // Toe landings for the beat phase: positions smoothed less than the envelopes (sigma 20 ms; at
  // 50 ms the landing is found up to 1/8 beat late above 150 BPM), and a landing must stop within
  // 5 % of leg length (~4 cm) of the floor: a 12 cm step lift smoothed down at speed stops its
  // toe at the top under the features' 15 %, which read the top of the step as a landing half a
  // step early (docs/tempo.md).
  double toe_smooth_s = 0.02;
  double landing_max_height_leg = 0.05;
};

// The motion's novelty channels, in the order motion_signals::channels holds them.
enum class motion_channel : std::uint8_t {
  deceleration,          // limb deceleration hits
  speed_minima,          // minima of the effectors' mean speed
  weight_effort_minima,  // minima of the Weight Effort (Shiratori et al. 2006)
  foot_landing,          // upward acceleration of an ankle near the floor
  hip_bounce,            // minima of the hip height
};
inline constexpr std::size_t k_motion_channel_count = 5;
// The channel as text: "deceleration", "speed_minima", "weight_effort_minima", "foot_landing", "hip_bounce".
std::string_view motion_channel_name(motion_channel c);

struct motion_signals {
  double frame_rate_hz = 0.0;
  std::size_t first_frame = 0;                // frame after a leading reference pose (0 if none)
  double height = 0.0;                        // body height, file units
  std::vector<double> body_speed_height_per_s;  // per frame from first_frame: mean point speed / height
  std::vector<double> displacement_height;      // per frame: mean point distance from the opening pose / height
  std::vector<double> landing_times_s;          // toe landings of both feet (features/foot_contact.h), capture s, sorted
  std::vector<novelty_envelope> channels;       // at the motion frame rate, start = time of first_frame;
                                           // channels[i] is motion_channel(i), named by motion_channel_name
  std::vector<double> pose;                   // per frame: root-relative positions / height, row-major
  std::size_t pose_dim = 0;
  std::vector<std::string> notes;
};

// Computes the signals. Fails (error_code::missing) when hips, wrists or ankles cannot be found
// (the message says how to map them with --joints), (error_code::value) with fewer than 8 frames.
result<motion_signals> compute_motion_signals(const motion& m, const joint_mapping* mapping = nullptr,
                                              const motion_signal_options& options = {});

// The dance leaves the lead-in for good: after the crossing, the displacement stays over the
// threshold for at least this fraction of this many seconds (sway in a held pose crosses it for
// a moment; 1 s is two beats at 120 BPM).
inline constexpr double k_dance_start_sustain_s = 1.0;
inline constexpr double k_dance_start_sustain_fraction = 0.8;
// What precedes that departure is no still lead-in when it goes this many times the threshold
// from the opening pose and is over the threshold a tenth of the time (its noise level, below,
// reaches the threshold): a dance that keeps coming back near its opening pose. The held lead-in
// poses of the heavy synthetic sweep (1.5 deg jitter) go at most 1.21 times the threshold, dances
// composed from synthetic takes that return near their pose 2.3-2.7 times (docs/tempo.md, "The
// octave and the comb on composed dances").
inline constexpr double k_dance_start_moving_lead_ratio = 2.0;

// End of the still lead-in. The opening pose is the mean pose of the first 0.25 s (after a
// reference pose). The dance starts where the mean displacement of the body's points from it
// first exceeds `still_displacement_height` body heights and stays over it
// (k_dance_start_sustain_*); when that happens within the first 0.5 s there is no lead-in.
// When what precedes it is no still lead-in (k_dance_start_moving_lead_ratio), the dance starts
// where it first exceeds the threshold. Otherwise the start is moved back to where it left the lead-in's own
// noise level (its 90th percentile plus a tenth of the threshold). A relative, position-based test: joint
// jitter in a held pose moves the points little even when it makes them fast. Returns the time (capture
// seconds; the first frame when there is no lead-in) and writes a confidence (0..1).
double find_dance_start(const motion_signals& s, double still_displacement_height, double& confidence);

}  // namespace dancecut
