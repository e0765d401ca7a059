// Per-frame signals of the whole body, beyond the arms and toes of Okada et al.'s rules: the
// level (hip height), the facing direction, travel across the floor and isolations (hips,
// chest, head moving against the rest of the body). The `dancecut` method turns them into
// per-count cues (segment/body_cues.h); docs/features.md and docs/segmentation.md section 4.
//
// Every signal is in body units (leg lengths, body heights) or degrees, so a threshold on it
// means the same on every skeleton and file unit. Arrays are indexed by motion frame; frames
// before feature_set::first_frame (and every frame of a signal whose joints are not found) are NaN.
#pragma once

#include <vector>

#include "dancecut/skeleton/body.h"
#include "dancecut/skeleton/motion.h"

namespace dancecut {

struct feature_set;

struct body_signals {
  // Hips joint above the floor (feature_set::floor_height), in leg lengths: ~1 standing, lower
  // crouched.
  std::vector<double> hip_height_leg;
  // Facing: the heading of the hip line (right hip -> left hip) turned a quarter, about the up
  // axis, clockwise seen from above, unwrapped over the take (a quarter turn to the dancer's left
  // subtracts 90; only its changes are used).
  std::vector<double> heading_deg;
  // The hips' position on the floor plane, in body heights (the two horizontal axes).
  std::vector<double> floor_a_body, floor_b_body;
  // Hip sway: the hips' offset from the ankles' midpoint along the hip line, leg lengths.
  std::vector<double> hip_sway_leg;
  // Chest twist: heading of the shoulder line minus heading of the hip line, degrees.
  std::vector<double> chest_twist_deg;
  // Head tilt: angle between the hips -> neck and neck -> head directions, degrees (NaN without
  // neck and head roles).
  std::vector<double> head_tilt_deg;
};

// The joints body_signals reads beyond feature_roles(): neck and head (optional).
// Computes the signals with one forward-kinematics pass over the analysed frames (extract_features
// reads them from its own pass instead). Expects `f`'s body measures, floor height and first
// frame to be set.
body_signals extract_body_signals(const motion& m, const body_roles& roles, const feature_set& f);

}  // namespace dancecut
