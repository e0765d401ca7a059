// Descriptors of choreography units, for searching a library and for joining units
// (docs/formats/library-sqlite.md says what each field is, its unit and why it was chosen).
//
//   const auto units = describe_units(motion, roles, features, grid, segmentation);
//   for (const unit_descriptor& u : *units) ... u.counts, u.pose, u.first.pose, u.last.velocity
//
// Every pose is in the dancer's root frame and in leg lengths, so units of the same number of
// counts compare across tempi, frame rates, body sizes, positions and facing directions:
//   origin  the hips joint of that frame;
//   x       lateral, towards the dancer's left (from the right hip joint to the left one, level);
//   y       up (body_measures::up);
//   z       forward (x cross y): the way the pelvis faces.
// Poses are flat arrays of float32: sample-major, then point (k_descriptor_points), then x, y, z.
// The pose trajectory samples each count at fractions 0, 1/4, 2/4, 3/4 (k_samples_per_count), on
// the count grid's own times, so it does not depend on the frame rate or the tempo.
#pragma once

#include <array>
#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "dancecut/core/error.h"
#include "dancecut/features/feature_set.h"
#include "dancecut/segment/count_grid.h"
#include "dancecut/segment/segmentation.h"
#include "dancecut/skeleton/body.h"
#include "dancecut/skeleton/motion.h"

namespace dancecut {

// The points of every pose, in blob order. The first five are the left side, the next five their
// right-side partners in the same order (the mirror swaps point i and i + 5 and negates x).
inline constexpr std::array<role, 10> k_descriptor_points = {
    role::left_elbow,  role::left_wrist,  role::left_knee,  role::left_ankle,  role::left_toe,
    role::right_elbow, role::right_wrist, role::right_knee, role::right_ankle, role::right_toe};
inline constexpr std::size_t k_pose_floats = k_descriptor_points.size() * 3;  // one sample
inline constexpr int k_samples_per_count = 4;
// The search key: the wrists and toes (points 1, 4, 6, 9) at k_key_samples evenly spaced
// fractions (i + 0.5) / k_key_samples of the unit: a fixed-length vector for any unit length.
inline constexpr std::array<std::size_t, 4> k_key_points = {1, 4, 6, 9};
inline constexpr int k_key_samples = 8;
inline constexpr std::size_t k_key_floats = k_key_points.size() * 3 * k_key_samples;  // 96
// Version of the descriptor definition; stored with every library so a change re-describes.
inline constexpr int k_descriptor_version = 1;

// The state at one end of a unit, for joining it to another (the compose issue).
struct join_descriptor {
  std::vector<float> pose;               // k_pose_floats: the pose at the frame, leg lengths, root frame
  std::vector<float> velocity;           // k_pose_floats: its rate of change, leg lengths per beat
  std::array<float, 3> root_velocity{};  // the hips' velocity in the root frame, leg lengths per beat
  float root_height = 0.0f;              // hips above the floor, leg lengths
  bool left_planted = false, right_planted = false;  // the foot's contact state at the frame
};

struct unit_descriptor {
  int counts = 0;                // length in counts
  double bpm = 0.0;              // 60 / the mean count length over the unit
  double symmetric_share = 0.0;  // share of the unit's frames with left-right symmetric arms, 0..1
  // Landings per half count, one character per half count ('x' = a landing nearest that half
  // count, '.' none): 2 * counts characters per foot.
  std::string left_feet, right_feet;
  int landings = 0;              // both feet
  double steps_per_count = 0.0;  // landings / counts
  double energy = 0.0;           // mean smoothed Weight Effort over the unit, rad/s
  double travel = 0.0;           // level distance of the hips from the first to the last frame, body heights
  double turn_deg = 0.0;         // heading change, degrees, counter-clockwise seen from above
  double level = 0.0;            // mean hip height above the floor, leg lengths
  std::vector<float> pose;       // counts * k_samples_per_count samples of k_pose_floats
  std::vector<float> pose_mirror;  // mirror_pose(pose): the unit danced left for right
  join_descriptor first, last;     // at the unit's first and last frame
};

// Describes every segment of `s`. `f` must come from `m` (extract_features with `roles`) and `grid`
// match it. Fails with error_code::missing when a descriptor point is not in `roles`, or
// error_code::value when the leg length is 0 or the grid does not match the motion.
result<std::vector<unit_descriptor>> describe_units(const motion& m, const body_roles& roles,
                                                    const feature_set& f, const count_grid& grid,
                                                    const segmentation& s);

// Describes the span [count a, count b] of the grid as one unit (a < b < grid.size()).
result<unit_descriptor> describe_span(const motion& m, const body_roles& roles, const feature_set& f,
                                      const count_grid& grid, std::size_t a, std::size_t b);

// The left-right mirror of any pose array laid out as above (whole samples): points i and i + 5
// swapped, x negated. Velocities mirror the same way.
std::vector<float> mirror_pose(std::span<const float> pose);

// The search key of a pose trajectory of `counts` counts (k_key_floats values).
std::vector<float> search_key(std::span<const float> pose, int counts);

}  // namespace dancecut
