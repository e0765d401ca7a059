// Weight Effort (weight_effort.h): the rotation angle ignores the quaternion sign and wraps, matches the
// quaternion product formula at every scale, and joint angular speeds sum.
#include "dancecut/features/weight_effort.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

namespace dancecut {
namespace {

using Eigen::Vector3d;

TEST(weight_effort, rotation_angle_ignores_quaternion_sign_and_wraps) {
  const Eigen::Quaterniond a(Eigen::AngleAxisd(0.0, Vector3d::UnitZ()));
  const Eigen::Quaterniond b(Eigen::AngleAxisd(std::numbers::pi / 6, Vector3d::UnitZ()));
  EXPECT_NEAR(rotation_angle_rad(a, b), std::numbers::pi / 6, 1e-12);
  const Eigen::Quaterniond neg_b(-b.w(), -b.x(), -b.y(), -b.z());
  EXPECT_NEAR(rotation_angle_rad(a, neg_b), std::numbers::pi / 6, 1e-12);
  // 179 deg -> -179 deg about the same axis is a 2 deg turn, not 358 (Euler wrap-around).
  const Eigen::Quaterniond c(Eigen::AngleAxisd(179.0 * std::numbers::pi / 180, Vector3d::UnitY()));
  const Eigen::Quaterniond d(Eigen::AngleAxisd(-179.0 * std::numbers::pi / 180, Vector3d::UnitY()));
  EXPECT_NEAR(rotation_angle_rad(c, d) * 180 / std::numbers::pi, 2.0, 1e-9);
}

TEST(weight_effort, rotation_angle_matches_the_quaternion_product_formula_at_every_scale) {
  // The chord formula (with its series below chord 1/16) against 2 atan2(|v|, |w|) of a^-1 b, on
  // random axes and base rotations, angles from 1e-9 rad to pi: both sides of the series switch.
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const auto random_axis = [&] { return Vector3d(u(rng), u(rng), u(rng)).normalized(); };
  double worst = 0.0;
  for (double theta = 1e-9; theta < std::numbers::pi; theta *= 1.37) {
    for (int k = 0; k < 20; ++k) {
      const Eigen::Quaterniond a(Eigen::AngleAxisd(3.0 * u(rng), random_axis()));
      const Eigen::Quaterniond b = a * Eigen::Quaterniond(Eigen::AngleAxisd(theta, random_axis()));
      const Eigen::Quaterniond d = a.conjugate() * b;
      const double reference = 2.0 * std::atan2(d.vec().norm(), std::abs(d.w()));
      const double got = rotation_angle_rad(a, b);
      if (theta > 1e-6) worst = std::max(worst, std::abs(got - reference) / reference);
      ASSERT_NEAR(got, theta, 1e-15 + 1e-12 * theta) << "theta " << theta;
    }
  }
  EXPECT_LT(worst, 1e-8);  // relative; below 1e-6 rad one ulp of a coefficient is already 1e-10 of it
}

TEST(weight_effort, sums_joint_angular_speeds) {
  const Eigen::Quaterniond id = Eigen::Quaterniond::Identity();
  const Eigen::Quaterniond r10(Eigen::AngleAxisd(0.1, Vector3d::UnitX()));
  const Eigen::Quaterniond r20(Eigen::AngleAxisd(0.2, Vector3d::UnitY()));
  const std::vector<Eigen::Quaterniond> prev = {id, id}, next = {r10, r20};
  EXPECT_NEAR(weight_effort_between(prev, next, 0.5), (0.1 + 0.2) / 0.5, 1e-12);
}

}  // namespace
}  // namespace dancecut
