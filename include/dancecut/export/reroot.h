// Rerooting a clip: moving it to the origin, facing forward, so clips can be chained.
//
// The whole motion is moved by one rigid transform M = R_up(yaw) * T(-c) (a turn about the up axis
// after a shift on the floor), chosen so that at the reference frame the hips stand over the origin
// and the dancer faces forward. Only the ROOT joints' channels change: for a root with local
// transform T(offset + p) * R, the new values satisfy offset + p' = R_up(yaw) * (offset + p - c) and
// R' = R_up(yaw) * R. The height along the up axis is unchanged (the dancer stays on the floor).
//
// R' is written back in the root's own rotation order (any order of its rotation channels):
//  - when the root's first rotation channel is about the up axis (e.g. Perfume's Yrotation
//    Xrotation Zrotation with Y up), R' = R_up(alpha + yaw) * (the rest), so only that channel
//    changes, by the constant yaw;
//  - otherwise, with three rotation channels about three distinct axes (e.g. CMU's Zrotation
//    Yrotation Xrotation), the three angles are solved from R' (Tait-Bryan decomposition),
//    picking of the two solutions the one nearest the previous frame's angles, each unwrapped to
//    within 180 degrees of it, so the curves stay continuous.
#pragma once

#include <array>
#include <cstddef>

#include "dancecut/core/error.h"
#include "dancecut/skeleton/body.h"
#include "dancecut/skeleton/motion.h"

namespace dancecut {

// The transform applied: world' = R_up(yaw_deg) * (world - translation), about the up axis.
struct reroot_transform {
  axis up = axis::y;
  double yaw_deg = 0.0;                          // turn about the up axis, right-handed, degrees
  std::array<double, 3> translation{0, 0, 0};    // c: the hips' floor position at the frame, file units
  std::array<double, 3> forward_before{0, 0, 1}; // the facing direction found (unit, on the floor)
};

// The forward direction a rerooted clip faces: +Z for a Y-up file, +Y for a Z-up file, +Z for an
// X-up file (so the up axis and forward are never the same).
std::array<double, 3> reroot_forward_axis(axis up);

// The facing direction of the dancer at `frame` on the floor (unit vector): (left hip - right hip)
// x up, from forward kinematics (the shoulders when a hip is missing; the root's orientation applied
// to reroot_forward_axis when neither pair is found). Fails with error_code::range when the frame is
// past the end.
result<std::array<double, 3>> facing_at(const motion& m, std::size_t frame, const body_roles& roles, axis up);

// The transform that puts the dancer of `m` at `frame` over the origin facing reroot_forward_axis(up).
result<reroot_transform> reroot_transform_at(const motion& m, std::size_t frame, const body_roles& roles, axis up);

// Applies `t` to frames [begin, end) of `m` in place (root channels only, see the file comment).
// Fails with error_code::usage, changing nothing, when a root lacks a position channel the move
// needs, or its rotation channels cannot express the turn (the up axis is not its first rotation
// channel and it does not have exactly three rotation channels about distinct axes); with
// error_code::range when the frames are past the end.
status apply_reroot(motion& m, const reroot_transform& t, std::size_t begin, std::size_t end);

}  // namespace dancecut
