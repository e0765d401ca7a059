// Euler (Tait-Bryan) angles of a rotation matrix, for writing rotations back as BVH channels.
#pragma once

#include <Eigen/Core>
#include <array>

namespace dancecut {

// Solves R = R_i(a) R_j(b) R_k(c) for distinct axes (i, j, k: 0 = X, 1 = Y, 2 = Z), column
// vectors, as BVH composes its rotation channels in file order. Of the two solutions (a, b, c) and
// (a + 180, 180 - b, c + 180) it returns the one nearest `ref_deg` (degrees, each angle unwrapped to
// within 180 degrees of its reference), so a curve solved frame by frame with the previous frame as
// reference stays continuous. In gimbal lock (cos b ~ 0) the third angle is kept at its reference
// and the first solved from the rest. Degrees.
std::array<double, 3> solve_tait_bryan_deg(const Eigen::Matrix3d& r, int i, int j, int k,
                                           const std::array<double, 3>& ref_deg);

}  // namespace dancecut
