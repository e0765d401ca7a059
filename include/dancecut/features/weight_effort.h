// Weight Effort after Shiratori, Nakazawa and Ikeuchi ("Dancing-to-Music Character Animation",
// Eurographics 2006; after Nakata et al. 2002's computable Laban features): the sum over joints
// of joint angular speed. Its local minima are the moments a dancer "stops" (motion rhythm),
// which Shiratori et al. use as segment boundaries and Okada et al. 2015 compare against.
//
// The angular speed of a joint is the rotation angle of q(t)^-1 q(t + dt) over dt, from the
// joint's local rotation quaternion, so it does not jump when an Euler angle wraps around.
#pragma once

#include <span>

#include <Eigen/Geometry>

namespace dancecut {

// Angle in radians, in [0, pi], of the rotation taking `a` to `b` (sign of the quaternions
// ignored: q and -q are the same rotation). Expects unit quaternions.
double rotation_angle_rad(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b);

// Sum over i of rotation_angle_rad(prev[i], next[i]) / dt_s: the Weight Effort between two
// frames of local joint rotations, rad/s. Expects equal sizes and dt_s > 0.
double weight_effort_between(std::span<const Eigen::Quaterniond> prev, std::span<const Eigen::Quaterniond> next,
                             double dt_s);

// The Weight Effort per frame from the n - 1 forward values between consecutive frames (`forward`,
// from weight_effort_between): the mean of the two differences around a frame (a central
// difference), the one difference at either end. `out` has n = forward.size() + 1 entries.
void weight_effort_per_frame(std::span<const double> forward, std::span<double> out);

}  // namespace dancecut
