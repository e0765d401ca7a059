#include "dancecut/features/elbow_angle.h"

#include <cassert>
#include <cmath>
#include <numbers>

#include <Eigen/Geometry>

namespace dancecut {

double elbow_angle_deg(const Eigen::Vector3d& shoulder, const Eigen::Vector3d& elbow, const Eigen::Vector3d& wrist) {
  const Eigen::Vector3d a = shoulder - elbow;
  const Eigen::Vector3d b = wrist - elbow;
  return std::atan2(a.cross(b).norm(), a.dot(b)) * (180.0 / std::numbers::pi);
}

void elbow_angles_deg(std::span<const Eigen::Vector3d> shoulder, std::span<const Eigen::Vector3d> elbow,
                      std::span<const Eigen::Vector3d> wrist, std::span<double> out) {
  assert(shoulder.size() == elbow.size() && elbow.size() == wrist.size() && wrist.size() == out.size());
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = elbow_angle_deg(shoulder[i], elbow[i], wrist[i]);
}

}  // namespace dancecut
