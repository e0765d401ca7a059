// The left-right mirror image of a dance on its own skeleton: the same dance with left and right
// exchanged (a step led with the left foot becomes one led with the right), as a choreographer
// "does it on the other side". Used by compose to offer every unit's mirror image as a unit too.
//
// Mirroring in the sagittal plane of the rest pose (the plane whose normal is the axis from the
// right hip to the left): with M that reflection, point p's partner q (its mirror image in the
// rest pose: itself on the midline) gets the local rotation M R_p M (a proper rotation: the
// reflection taken twice) and the translation M t_p, so every world position of the mirrored
// dance is P'_q = M P_p. This needs a symmetric skeleton (every point's mirror image is a point
// of the same depth whose parent is the parent's mirror image), as mocap skeletons are; the
// partners are found from the rest pose's geometry, not from names.
#pragma once

#include <vector>

#include "dancecut/core/error.h"
#include "dancecut/skeleton/body.h"
#include "dancecut/skeleton/motion.h"

namespace dancecut {

struct mirror_map {
  std::vector<int> partner;  // per point, the point that is its mirror image (itself on the midline)
  int lateral_axis = 0;      // the axis normal to the mirror plane (0 x, 1 y, 2 z)
};

// Finds every point's mirror partner in the rest pose (all channels zero). Fails with
// error_code::missing when the hips are not found, error_code::value when the hips do not lie
// along one axis, a point has no mirror image within 2 % of the skeleton's size, the partners'
// parents do not match, or a joint's rotation has fewer than three distinct channel axes.
result<mirror_map> find_mirror_map(const skeleton& s, const body_roles& roles);

// The mirror image of `m` (same skeleton, frame rate and frame count): every world position of
// point map.partner[p] is point p's reflected in the plane through the origin normal to the
// lateral axis. Each joint's Euler angles are solved nearest its previous frame's. Linear in
// frames x points.
motion mirror_motion(const motion& m, const mirror_map& map);

}  // namespace dancecut
