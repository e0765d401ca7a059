// Per-count pose trajectories and how much they change from one window of counts to the next:
// the shape of the arm figure and the pattern of the feet, sampled on the count phase, so that a
// new figure of the same symmetry or a new foot pattern under the same arms shows as a change
// while a figure that repeats does not.
//
// Each count interval [k, k + 1) is sampled at `samples_per_count` phases (u = k + s / S, the
// nearest frame). At each sample:
//   arms  both wrists in the hips' frame (feature_set::left/right_wrist_body_leg), leg lengths
//         (6 values: the figure, body-size free);
//   feet  the two toes' heights above the floor, summed and their absolute difference, leg
//         lengths: which foot steps does not matter (a step pattern that alternates feet repeats
//         every period), what the feet do on which part of the count does (a step lifts one toe,
//         a jump both, a hold none, a kick one high; syncopation moves the lift on the phase).
//         Toe speeds were tried too: with 1 degree of joint jitter they add more noise than
//         pattern (docs/segmentation.md 4).
// The trajectory of W counts from count a is the W * S samples from u = a. The self-similarity
// matrix of these trajectories (distance = RMS over the samples of the Euclidean distance of the
// sample vectors, leg lengths) is read as Foote's novelty (J. Foote, "Automatic audio segmentation
// using a measure of audio novelty", ICME 2000): with a checkerboard kernel of one trajectory on
// each side of count k, the novelty is the distance between the W counts after k and the W counts
// before k. A figure of period W or 2W that goes on is no change: the change at k is the smaller of
// the distances of the W counts after k to the W counts before and to the W counts before those
// (the preceding counts repeat: no boundary).
#pragma once

#include <cstddef>
#include <vector>

#include "dancecut/features/feature_set.h"
#include "dancecut/segment/count_grid.h"

namespace dancecut {

struct pose_trajectory_options {
  int window_counts = 2;      // W: counts in one trajectory (a 2-count figure's period)
  int samples_per_count = 8;  // S: samples on the count phase (eighth counts)
  // Where count k's samples start, counts from count k: a step lifts the foot up to 3/4 count
  // before it lands on the count, so the feet's count is taken from half a count before it.
  double arm_phase_offset_counts = 0.0;
  double foot_phase_offset_counts = -0.5;
};

struct pose_trajectory_changes {
  // Per count k (size = grid counts): the change at k as above, leg lengths; 0 where fewer than
  // W counts lie on either side or a window has no analysed frame.
  std::vector<double> arm_change_leg, foot_change_leg;
  // Per count k: how much the highest toe over the W counts after k (from the feet's phase
  // offset) differs from the highest over the W counts before, leg lengths: a hold (the toes stay
  // down) against stepping, jumping or kicking. No repeat rule: every foot pattern of the
  // vocabularies lifts a toe in every 2 counts, so the highest toe repeats with period W.
  std::vector<double> foot_lift_change_leg;
  // Per count k: how much a wrist's path over the W counts after k (in the hips' frame, summed
  // over the samples, per count) differs from its path over the W counts before, leg lengths per
  // count, the larger of the two wrists: a held pose against a moving arm, whose wrists may sit
  // near each other on average. No repeat rule (a figure of period W or 2W travels the same path
  // in every W counts).
  std::vector<double> arm_motion_change_leg;
};

// Computes the changes on the grid. Expects a grid built for these features (same frames);
// options outside 1..16 counts / 1..32 samples are clamped into that range.
pose_trajectory_changes pose_trajectory_change(const feature_set& f, const count_grid& grid,
                                               const pose_trajectory_options& o = {});

}  // namespace dancecut
