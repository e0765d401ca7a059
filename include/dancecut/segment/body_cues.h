// Per-count cues of the whole body for the `dancecut` method (docs/segmentation.md section 4):
// what the feet, the level, the facing, the travel and the isolations do in each count, and how
// much that changes from the counts before a count to the counts after it.
//
// Each cue is a value per count interval [k, k + 1) in body or beat units:
//   level        mean hip height above the floor, leg lengths
//   heading      mean facing, degrees (unwrapped)
//   travel       the hips' floor displacement over the count, body heights per count (2-D)
//   sway / twist / tilt   peak-to-peak hip sway (leg lengths), chest twist and head tilt (degrees)
//   kick         highest toe over the count, leg lengths
//   foot rhythm  the toe speeds' Fourier components on the count phase: both feet at 1/2, 1 and 2
//                cycles a count (every other count, every count or on the "and", half counts) and
//                left minus right at 1/2 a cycle (which foot leads), leg lengths/s; the mean speed
// A change at count k compares the mean over the `body_window_counts` counts before k with the
// mean over those after (a whole period of a 2-count figure on each side, so a repeating figure
// is no change), divided by that cue's step: a change of one step is what one kind of change
// must show to make a boundary on its own. Steps are in segment_options (and the parameter block).
// A leading-foot switch (the same foot landing twice in a row on consecutive steps) is an event.
// Two more kinds compare pose trajectories sampled on the count phase (features/pose_trajectory.h,
// after Foote's self-similarity novelty): the arm shape (both wrists in the hips' frame, leg
// lengths: a new figure of the same symmetry) and the foot pattern (toe heights, leg lengths: a
// new step pattern under the same arms), each divided by its step, or by its texture factor times
// a percentile of the dance's changes when that is larger (a dance whose arms never repeat).
// Two more pose measures tell a hold from stepping (the highest toe over 2 counts) and a held
// pose from a moving arm (each wrist's path over 2 counts); each is scored with its kind, the foot
// pattern or the arm shape, as the larger of the two ratios.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "dancecut/core/error.h"
#include "dancecut/features/feature_set.h"
#include "dancecut/segment/count_grid.h"

namespace dancecut {

struct segment_options;

// The kinds of body change scored (bits; the boundary cues cue_level... in segmentation.h).
struct body_cue_values {
  // Per count interval k (size = counts - 1; NaN where nothing was analysed).
  std::vector<double> level_leg, heading_deg, travel_a_body, travel_b_body, sway_leg, twist_deg, tilt_deg,
      kick_leg, step_beat_leg_per_s, step_phase_deg;
  // Per count k (size = counts): the change ratios (value change / step) and the events.
  std::vector<double> level_change, turn_change, travel_change, isolation_change, footwork_change;
  // Per count k: the pose trajectories' change (features/pose_trajectory.h), leg lengths, and its
  // ratio to the step in use (arm_shape_step_leg / foot_pattern_step_leg or the texture step).
  std::vector<double> arm_shape_leg, foot_pattern_leg, arm_shape_change, foot_pattern_change;
  // Per count k: the highest toe's change (features/pose_trajectory.h, hold against stepping),
  // leg lengths, and its ratio to foot_lift_step_leg or the texture step; scored with the foot
  // pattern (the larger of the two ratios).
  std::vector<double> foot_lift_leg, foot_lift_change;
  // Per count k: the wrists' path change (features/pose_trajectory.h, a held pose against a
  // moving arm), leg lengths per count, and its ratio to arm_motion_step_leg_per_count or the
  // texture step; scored with the arm shape (the larger of the two ratios).
  std::vector<double> arm_motion_leg, arm_motion_change;
  // Per count k: the landing pattern's change (segment_options::landing_pattern_*), landings
  // left unmatched, and its ratio to landing_pattern_step_landings; scored with its own weight
  // under the foot_pattern cue. 0 on odd counts of a phrase and where a window leaves the grid.
  std::vector<double> landing_pattern_landings, landing_pattern_change;
  double landing_pattern_step_used = 0.0;  // the step it was divided by, landings (or the texture step)
  std::vector<std::uint8_t> lead_switch;  // 1: the foot landing at k also made the step before
  // The steps the pose ratios were divided by, leg lengths (the option, or the texture step).
  double arm_shape_step_used_leg = 0.0, foot_pattern_step_used_leg = 0.0, foot_lift_step_used_leg = 0.0,
         arm_motion_step_used_leg = 0.0;
  // The score each count gets from the body cues (segment_options::body_cue_weight times the
  // ratios above their dead zone, summed, plus the lead-switch weight, plus arm_shape_weight and
  // foot_pattern_weight times the pose ratios above the dead zone).
  std::vector<double> score;
};

// The boundary cue bits (segmentation.h: cue_level ... cue_foot_pattern) of count k: each kind
// whose change reaches one step (the lead switch counts as footwork).
std::uint32_t body_cue_bits(const body_cue_values& c, std::size_t k);

// Fails with error_code::value naming the option when a body cue option is out of range (steps
// must be > 0, the window 1..16 counts, the dead zone in [0, 1)).
status check_body_cue_options(const segment_options& o);

// Computes the cue values, changes and scores on the grid.
body_cue_values compute_body_cues(const feature_set& f, const count_grid& grid, const segment_options& o);

}  // namespace dancecut
