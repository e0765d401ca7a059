// Euler angles back from a rotation (euler.h): for every one of the six channel orders, angles
// composed into a matrix and solved come back as the same rotation, the branch nearest the
// reference is chosen and unwrapped, and gimbal lock keeps the third angle's reference.
#include "dancecut/skeleton/euler.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <array>
#include <cmath>
#include <random>

namespace dancecut {
namespace {

Eigen::Matrix3d about(int axis, double deg) {
  const Eigen::Vector3d a = Eigen::Vector3d::Unit(axis);
  return Eigen::AngleAxisd(deg * M_PI / 180.0, a).toRotationMatrix();
}

Eigen::Matrix3d compose(int i, int j, int k, const std::array<double, 3>& deg) {
  return about(i, deg[0]) * about(j, deg[1]) * about(k, deg[2]);
}

constexpr std::array<std::array<int, 3>, 6> k_orders = {
    {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}}};

TEST(euler_from_matrix, recovers_the_rotation_in_all_six_orders) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> angle(-179.0, 179.0), middle(-85.0, 85.0);
  for (const auto& o : k_orders) {
    for (int n = 0; n < 200; ++n) {
      const std::array<double, 3> deg = {angle(rng), middle(rng), angle(rng)};
      const Eigen::Matrix3d r = compose(o[0], o[1], o[2], deg);
      // With the true angles as reference the same angles come back.
      const std::array<double, 3> got = euler_from_matrix(r, o[0], o[1], o[2], deg);
      for (int c = 0; c < 3; ++c)
        EXPECT_NEAR(got[static_cast<std::size_t>(c)], deg[static_cast<std::size_t>(c)], 1e-6);
      // With any reference the angles are the same rotation.
      const std::array<double, 3> any = euler_from_matrix(r, o[0], o[1], o[2], {0.0, 0.0, 0.0});
      EXPECT_LT((compose(o[0], o[1], o[2], any) - r).norm(), 1e-9) << o[0] << o[1] << o[2];
    }
  }
}

TEST(euler_from_matrix, picks_the_solution_nearest_the_reference_and_unwraps) {
  // (a, b, c) and (a + 180, 180 - b, c + 180) are the same rotation; the reference decides.
  const std::array<double, 3> deg = {30.0, 40.0, 50.0};
  const Eigen::Matrix3d r = compose(2, 0, 1, deg);
  const std::array<double, 3> other = euler_from_matrix(r, 2, 0, 1, {210.0, 140.0, 230.0});
  EXPECT_NEAR(other[0], 210.0, 1e-6);
  EXPECT_NEAR(other[1], 140.0, 1e-6);
  EXPECT_NEAR(other[2], 230.0, 1e-6);
  EXPECT_LT((compose(2, 0, 1, other) - r).norm(), 1e-9);
  // A reference a full turn away: each angle unwrapped to within 180 degrees of it.
  const std::array<double, 3> turned = euler_from_matrix(r, 2, 0, 1, {390.0, 40.0, -310.0});
  EXPECT_NEAR(turned[0], 390.0, 1e-6);
  EXPECT_NEAR(turned[1], 40.0, 1e-6);
  EXPECT_NEAR(turned[2], -310.0, 1e-6);
}

TEST(euler_from_matrix, a_curve_solved_frame_by_frame_stays_continuous) {
  // A spin about the first axis through several turns: each frame's reference is the last answer.
  std::array<double, 3> ref = {0.0, 10.0, 5.0};
  for (int f = 1; f <= 200; ++f) {
    const std::array<double, 3> deg = {9.0 * f, 10.0, 5.0};
    const std::array<double, 3> got = euler_from_matrix(compose(1, 0, 2, deg), 1, 0, 2, ref);
    EXPECT_NEAR(got[0], deg[0], 1e-6) << f;
    EXPECT_LT(std::abs(got[0] - ref[0]), 10.0);
    ref = got;
  }
}

TEST(euler_from_matrix, gimbal_lock_keeps_the_third_angle) {
  // b = 90: only a + c (or a - c) is defined; the third angle keeps its reference.
  for (const auto& o : k_orders) {
    const std::array<double, 3> deg = {20.0, 90.0, 35.0};
    const Eigen::Matrix3d r = compose(o[0], o[1], o[2], deg);
    const std::array<double, 3> got = euler_from_matrix(r, o[0], o[1], o[2], {0.0, 90.0, 35.0});
    EXPECT_NEAR(got[2], 35.0, 1e-6);
    EXPECT_LT((compose(o[0], o[1], o[2], got) - r).norm(), 1e-6) << o[0] << o[1] << o[2];
  }
}

}  // namespace
}  // namespace dancecut
