// The per-frame feature table (`dancecut features --csv`): one row per motion frame, so a user can
// plot and check the signals the rules see. Columns (units in the names):
//   frame, time_s, [count, label] (when a count grid is given: the nearest count's index and
//   its "P.C" label, blank away from counts), analysed (0 for the reference pose),
//   left_elbow_deg, right_elbow_deg, elbow_diff_deg, symmetric_raw, symmetric,
//   left_toe_speed_leg_per_s, left_toe_accel_leg_per_s2, left_toe_height_leg, left_contact,
//   left_landing, (the same for right), weight_effort_rad_per_s, weight_effort_smooth_rad_per_s,
//   effort_minimum, symmetry_switch (1 on the first frame of a new cleaned state), left_takeoff,
//   right_takeoff, and with a grid arm_shape_change_leg, foot_pattern_change_leg (the pose
//   trajectories' change at each count, features/pose_trajectory.h; blank away from counts).
//   Documented in docs/formats/features-csv.md.
// Values of frames not analysed are empty.
#pragma once

#include <ostream>

#include "dancecut/features/feature_set.h"
#include "dancecut/segment/count_grid.h"

namespace dancecut {

// Writes the table with a header row. `grid` may be null (no count columns).
void write_features_csv(std::ostream& out, const feature_set& f, const count_grid* grid);

}  // namespace dancecut
