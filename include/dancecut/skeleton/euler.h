// Euler (Tait-Bryan) angles back from a rotation: the inverse of composing a joint's rotation
// channels, for writers that change rotations (re-rooting a clip, retiming and blending units).
#pragma once

#include <array>

#include <Eigen/Core>

namespace dancecut {

// Solves R = R_i(a) R_j(b) R_k(c) for three distinct axes i, j, k (0 x, 1 y, 2 z; the channel
// order of a BVH joint), returning (a, b, c) in degrees. Of the two solutions (a, b, c) and
// (a + 180, 180 - b, c + 180) it returns the one nearest `ref_deg`, each angle unwrapped to within
// 180 degrees of its reference, so a curve solved frame by frame with the previous frame as
// reference stays continuous. In gimbal lock (cos b ~ 0) the third angle keeps its reference and
// the first is solved from the rest. No allocation.
std::array<double, 3> euler_from_matrix(const Eigen::Matrix3d& r, int i, int j, int k, const std::array<double, 3>& ref_deg);

}  // namespace dancecut
