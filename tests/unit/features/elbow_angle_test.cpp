// The elbow angle (elbow_angle.h): straight, right and folded arms, accurate near straight where acos is not,
// zero for a degenerate segment.
#include "dancecut/features/elbow_angle.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

namespace dancecut {
namespace {

using Eigen::Vector3d;

TEST(elbow_angle, straight_right_and_folded_arms) {
  const Vector3d shoulder(0, 0, 0), elbow(1, 0, 0);
  EXPECT_NEAR(elbow_angle_deg(shoulder, elbow, Vector3d(2, 0, 0)), 180.0, 1e-12);
  EXPECT_NEAR(elbow_angle_deg(shoulder, elbow, Vector3d(1, 1, 0)), 90.0, 1e-12);
  EXPECT_NEAR(elbow_angle_deg(shoulder, elbow, Vector3d(0.2, 0.0, 0.0)), 0.0, 1e-12);
  EXPECT_NEAR(elbow_angle_deg(shoulder, elbow, Vector3d(1.5, 0.5, 0)), 135.0, 1e-12);
}

TEST(elbow_angle, accurate_near_straight_where_acos_is_not) {
  // 1e-7 degrees from straight: atan2 resolves it, acos of the cosine would round to 180.
  const double eps_rad = 1e-7 * std::numbers::pi / 180.0;
  const Vector3d w(1.0 + std::cos(eps_rad), std::sin(eps_rad), 0.0);
  EXPECT_NEAR(elbow_angle_deg(Vector3d(0, 0, 0), Vector3d(1, 0, 0), w), 180.0 - 1e-7, 1e-12);
}

TEST(elbow_angle, degenerate_segment_gives_zero) {
  EXPECT_EQ(elbow_angle_deg(Vector3d(1, 0, 0), Vector3d(1, 0, 0), Vector3d(2, 0, 0)), 0.0);
}

}  // namespace
}  // namespace dancecut
