#include "dancecut/features/features_csv.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "dancecut/core/format.h"
#include "dancecut/core/time.h"
#include "dancecut/features/pose_trajectory.h"

namespace dancecut {

namespace {

// A cell: the number at `precision` decimals, or empty when it is not finite (core/format.h).
void put(std::string& line, double v, int precision = 6) {
  line.push_back(',');
  append_fixed(line, v, precision, non_finite::empty);
}
void put_int(std::string& line, long long v) {
  line.push_back(',');
  line += std::to_string(v);
}

}  // namespace

void write_features_csv(std::ostream& out, const feature_set& f, const count_grid* grid) {
  out << "frame,time_s";
  if (grid) out << ",count,label";
  out << ",analysed,left_elbow_deg,right_elbow_deg,elbow_diff_deg,symmetric_raw,symmetric"
         ",left_toe_speed_leg_per_s,left_toe_accel_leg_per_s2,left_toe_height_leg,left_contact,left_landing"
         ",right_toe_speed_leg_per_s,right_toe_accel_leg_per_s2,right_toe_height_leg,right_contact,right_"
         "landing"
         ",weight_effort_rad_per_s,weight_effort_smooth_rad_per_s,effort_minimum"
         ",symmetry_switch,left_takeoff,right_takeoff";
  if (grid)
    out << ",arm_shape_change_leg,foot_pattern_change_leg"
           ",foot_lift_change_leg,arm_motion_change_leg_per_count";
  out << '\n';
  // Per count (with a grid): the pose trajectories' change at the count (features/pose_trajectory.h).
  const pose_trajectory_changes pose = grid ? pose_trajectory_change(f, *grid) : pose_trajectory_changes{};
  const auto put_count_cues = [&](std::string& line, std::int64_t k) {
    if (!grid) return;
    if (k < 0) {
      line += ",,,,";
      return;
    }
    const auto i = static_cast<std::size_t>(k);
    put(line, pose.arm_change_leg[i], 4);
    put(line, pose.foot_change_leg[i], 4);
    put(line, pose.foot_lift_change_leg[i], 4);
    put(line, pose.arm_motion_change_leg[i], 4);
  };
  std::vector<std::uint8_t> lland(f.num_frames, 0), rland(f.num_frames, 0), emin(f.num_frames, 0);
  std::vector<std::uint8_t> sw(f.num_frames, 0), ltake(f.num_frames, 0), rtake(f.num_frames, 0);
  for (std::size_t s : f.symmetry_switches) sw[s] = 1;
  for (std::size_t t : f.left_foot.takeoffs) ltake[t] = 1;
  for (std::size_t t : f.right_foot.takeoffs) rtake[t] = 1;
  for (std::size_t l : f.left_foot.landings) lland[l] = 1;
  for (std::size_t l : f.right_foot.landings) rland[l] = 1;
  for (std::size_t m : f.effort_minima) emin[m] = 1;
  // The count whose nearest frame is this frame.
  std::vector<std::int64_t> count_of(f.num_frames, -1);
  if (grid)
    for (std::size_t k = 0; k < grid->size(); ++k) {
      const auto fr = grid->frame(k);
      if (fr >= 0 && static_cast<std::size_t>(fr) < f.num_frames) count_of[static_cast<std::size_t>(fr)] = static_cast<std::int64_t>(k);
    }
  std::string line;
  for (std::size_t i = 0; i < f.num_frames; ++i) {
    line.clear();
    line += std::to_string(i);
    put(line, time_at(static_cast<std::int64_t>(i), f.frame_time_s), 4);
    if (grid) {
      if (count_of[i] >= 0) {
        put_int(line, count_of[i]);
        line += "," + grid->label(static_cast<std::size_t>(count_of[i]));
      } else {
        line += ",,";
      }
    }
    const bool analysed = i >= f.first_frame;
    put_int(line, analysed ? 1 : 0);
    if (!analysed) {
      line.append(21, ',');
      if (grid) line += ",,,,";  // the count cues' columns (put_count_cues)
      line += '\n';
      out << line;
      continue;
    }
    put(line, f.left_elbow_deg[i], 3);
    put(line, f.right_elbow_deg[i], 3);
    put(line, std::abs(f.left_elbow_deg[i] - f.right_elbow_deg[i]), 3);
    put_int(line, f.symmetric_raw[i]);
    put_int(line, f.symmetric[i]);
    for (int side = 0; side < 2; ++side) {
      const foot_signals& ft = side == 0 ? f.left_foot : f.right_foot;
      put(line, ft.speed_leg_per_s[i], 4);
      put(line, ft.accel_leg_per_s2[i], 3);
      put(line, ft.height_leg[i], 4);
      put_int(line, ft.contact[i]);
      put_int(line, side == 0 ? lland[i] : rland[i]);
    }
    put(line, f.weight_effort_rad_per_s[i], 4);
    put(line, f.weight_effort_smooth_rad_per_s[i], 4);
    put_int(line, emin[i]);
    put_int(line, sw[i]);
    put_int(line, ltake[i]);
    put_int(line, rtake[i]);
    put_count_cues(line, count_of[i]);
    line += '\n';
    out << line;
  }
}

}  // namespace dancecut
