// Elbow angle: the angle at the elbow between the upper arm and the forearm (Okada et al. 2015,
// section 4.2.1: the elbows have one degree of freedom apart from twist, so comparing the two
// elbow angles tells a symmetric arm movement from an asymmetric one).
#pragma once

#include <span>

#include <Eigen/Core>

namespace dancecut {

// Angle in degrees, in [0, 180], between elbow->shoulder and elbow->wrist: 180 for a straight arm,
// about 90 for a right angle. Computed as atan2(|a x b|, a . b), which stays accurate near 0 and
// 180 degrees where acos loses digits. A zero-length segment gives 0 (atan2(0, 0)).
double elbow_angle_deg(const Eigen::Vector3d& shoulder, const Eigen::Vector3d& elbow, const Eigen::Vector3d& wrist);

// The same for a run of frames: out[i] = elbow_angle_deg(shoulder[i], elbow[i], wrist[i]).
// Expects all four spans to have the same size.
void elbow_angles_deg(std::span<const Eigen::Vector3d> shoulder, std::span<const Eigen::Vector3d> elbow,
                      std::span<const Eigen::Vector3d> wrist, std::span<double> out);

}  // namespace dancecut
