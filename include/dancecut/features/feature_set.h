// The per-frame signals the segmentation rules use, extracted from a motion in one pass:
// elbow angles and the arm symmetry state (Okada et al. 2015, 4.2), toe speed, acceleration,
// height and contacts with their landings (4.3), and Shiratori et al.'s Weight Effort (5.2).
//
// Every array is indexed by motion frame (size = motion.num_frames). Frames before
// `first_frame` (the leading reference pose, left out by default) hold NaN in the real-valued
// arrays and 0 in the states, and no event is detected there.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "dancecut/core/error.h"
#include "dancecut/features/body_signals.h"
#include "dancecut/features/foot_contact.h"
#include "dancecut/skeleton/body.h"
#include "dancecut/skeleton/motion.h"

namespace dancecut {

// Every threshold of the feature extraction, with its unit. The defaults are justified in
// docs/features.md (measured on the Perfume, CMU and Bandai Namco takes in ../shared/data).
struct feature_options {
  // Arms are symmetric when the elbow angles differ by less than this.
  double symmetry_threshold_deg = 30.0;
  // Runs of one symmetry state shorter than this are noise (the paper's alpha = 7 frames at
  // 40 fps, held as a duration so every frame rate behaves the same); converted with frame_at.
  double alpha_s = 0.175;
  // Landing / take-off thresholds, relative to the leg length.
  contact_thresholds contact{};
  // Gaussian sigma applied to the toe speed before thresholds and the acceleration.
  double speed_smoothing_s = 0.025;
  // The floor is this percentile of both toes' heights over the analysed frames (robust to
  // jumps, a few bad frames and a floor that is not at height 0).
  double floor_percentile = 5.0;
  // Gaussian sigma of the Weight Effort smoothing (the raw curve has a minimum at nearly every
  // frame of mocap noise; see docs/features.md).
  double effort_smoothing_s = 0.1;
  // A Weight Effort minimum must be the lowest value within this many seconds on either side.
  double effort_minima_half_window_s = 0.2;
  // Analyse the leading reference pose (T-pose frame) too. Off by default: its jump into the
  // first real pose would read as a huge movement.
  bool include_reference_pose = false;

  // ok, or error_code::value naming the first field out of range and its allowed range.
  status validate() const;
};

// One foot's signals and events.
struct foot_signals {
  std::vector<double> speed_leg_per_s;
  std::vector<double> accel_leg_per_s2;
  std::vector<double> height_leg;        // above the per-file floor
  std::vector<std::uint8_t> contact;     // 1 while planted
  std::vector<std::size_t> landings;     // motion frames
  std::vector<std::size_t> takeoffs;     // motion frames
};

struct feature_set {
  std::string source;                    // motion::source
  std::size_t num_frames = 0;            // of the motion
  double frame_time_s = 0.0;
  std::size_t first_frame = 0;           // first analysed frame
  std::size_t alpha_frames = 0;          // alpha_s in frames (frame_at, nearest)
  feature_options options;
  body_measures body;
  reference_pose reference;
  std::string roles_convention;          // body_roles::convention
  double floor_height = 0.0;             // file units along body.up

  std::vector<double> left_elbow_deg, right_elbow_deg;
  std::vector<std::uint8_t> symmetric_raw;    // before run cleaning
  std::vector<std::uint8_t> symmetric;        // after run cleaning
  std::vector<std::size_t> symmetry_switches; // motion frames where the cleaned state changes
  foot_signals left_foot, right_foot;
  // Wrist positions relative to the hips joint, in the hips' own frame, in leg lengths (the arm
  // pattern as the body sees it, whatever way the dancer faces); used by the `dancecut` method.
  std::vector<Eigen::Vector3d> left_wrist_body_leg, right_wrist_body_leg;
  std::vector<double> weight_effort_rad_per_s;         // raw sum of joint angular speeds
  std::vector<double> weight_effort_smooth_rad_per_s;  // Gaussian-smoothed
  std::vector<std::size_t> effort_minima;              // local minima of the smoothed curve
  std::size_t effort_minima_half_window = 0;           // frames, used for effort_minima
  // Level, facing, travel and isolations (features/body_signals.h).
  body_signals body_motion;
};

// The roles extract_features needs: hips, shoulders, elbows, wrists, hips, knees, ankles, toes.
std::span<const role> feature_roles();

// Extracts every feature. `roles` defaults to find_body_roles(m.skeleton). Fails with
// error_code::missing when the motion has fewer than 3 frames to analyse, when a needed role is
// absent (the message says which and how to map it with --joints) or the leg length is 0; with
// error_code::value when an option is out of range (negative threshold, alpha_s < 0).
// Linear in frames; runs forward kinematics frame by frame into fixed buffers.
result<feature_set> extract_features(const motion& m, const feature_options& options = {},
                                     const body_roles* roles = nullptr);

// Local minima of the smoothed Weight Effort over [first_frame, num_frames) with the given half
// window (frames), as motion frames (see local_minima in features/signal.h).
std::vector<std::size_t> effort_minima(const feature_set& f, std::size_t half_window_frames);

}  // namespace dancecut
