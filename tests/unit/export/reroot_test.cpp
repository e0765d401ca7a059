#include "dancecut/export/reroot.h"

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "dancecut/skeleton/forward_kinematics.h"
#include "test_motion.h"

namespace dancecut {
namespace {

using testing::test_motion;
using testing::test_motion_spec;

// FK of every frame of the rerooted motion equals the original's FK moved by the transform.
void expect_rigidly_moved(const motion& before, const motion& after, const reroot_transform& t) {
  auto a = forward_kinematics(before);
  auto b = forward_kinematics(after);
  ASSERT_TRUE(a && b);
  const Eigen::Vector3d up = t.up == axis::y ? Eigen::Vector3d::UnitY() : Eigen::Vector3d::UnitZ();
  const Eigen::Matrix3d q = Eigen::AngleAxisd(t.yaw_deg * std::numbers::pi / 180.0, up).toRotationMatrix();
  const Eigen::Vector3d c(t.translation[0], t.translation[1], t.translation[2]);
  double worst = 0.0;
  for (std::size_t f = 0; f < a->num_frames; ++f) {
    for (std::size_t p = 0; p < a->num_points; ++p) {
      const Eigen::Vector3d want = q * (a->position(f, p) - c);
      worst = std::max(worst, (b->position(f, p) - want).norm());
    }
  }
  EXPECT_LT(worst, 1e-7) << "largest FK difference after reroot, cm";
}

class reroot_orders : public ::testing::TestWithParam<std::string> {};

TEST_P(reroot_orders, moves_rigidly_to_origin_facing_plus_z_and_touches_only_root_channels) {
  test_motion_spec spec;
  spec.root_rotation = GetParam();
  spec.smooth = false;  // arbitrary root orientations, including far from upright
  const motion m = test_motion(spec);
  const body_roles roles = find_body_roles(m.skeleton);
  const std::size_t frame = 17;
  auto t = reroot_transform_at(m, frame, roles, axis::y);
  ASSERT_TRUE(t) << t.error().describe();
  motion r = m;
  ASSERT_TRUE(apply_reroot(r, *t, 0, r.num_frames));
  expect_rigidly_moved(m, r, *t);

  // Faces +Z with the hips over the origin at the reference frame.
  auto f = facing_at(r, frame, roles, axis::y);
  ASSERT_TRUE(f);
  EXPECT_NEAR((*f)[2], 1.0, 1e-9);
  EXPECT_NEAR((*f)[0], 0.0, 1e-9);
  auto fk = forward_kinematics(r, fk_options{frame, 1, false});
  ASSERT_TRUE(fk);
  const Eigen::Vector3d hips = fk->position(0, static_cast<std::size_t>(roles[role::hips]));
  EXPECT_NEAR(hips.x(), 0.0, 1e-9);
  EXPECT_NEAR(hips.z(), 0.0, 1e-9);
  auto fk0 = forward_kinematics(m, fk_options{frame, 1, false});
  EXPECT_NEAR(hips.y(), fk0->position(0, static_cast<std::size_t>(roles[role::hips])).y(), 1e-9) << "height kept";

  // Only the root's 6 channels change.
  for (std::size_t fr = 0; fr < m.num_frames; ++fr) {
    for (std::size_t c = 6; c < m.skeleton.num_channels(); ++c) ASSERT_EQ(m.frame(fr)[c], r.frame(fr)[c]);
  }
}

INSTANTIATE_TEST_SUITE_P(all_six, reroot_orders,
                         ::testing::Values("Xrotation Yrotation Zrotation", "Xrotation Zrotation Yrotation",
                                           "Yrotation Xrotation Zrotation", "Yrotation Zrotation Xrotation",
                                           "Zrotation Xrotation Yrotation", "Zrotation Yrotation Xrotation"));

TEST(reroot, yaw_first_order_changes_only_the_yaw_channel_by_a_constant) {
  test_motion_spec spec;
  spec.root_rotation = "Yrotation Xrotation Zrotation";  // Perfume's root order
  const motion m = test_motion(spec);
  const body_roles roles = find_body_roles(m.skeleton);
  auto t = reroot_transform_at(m, 0, roles, axis::y);
  ASSERT_TRUE(t);
  motion r = m;
  ASSERT_TRUE(apply_reroot(r, *t, 0, r.num_frames));
  for (std::size_t f = 0; f < m.num_frames; ++f) {
    EXPECT_NEAR(r.frame(f)[3] - m.frame(f)[3], t->yaw_deg, 1e-9);
    EXPECT_EQ(r.frame(f)[4], m.frame(f)[4]);
    EXPECT_EQ(r.frame(f)[5], m.frame(f)[5]);
  }
}

TEST(reroot, solved_angles_stay_continuous_on_a_smooth_motion) {
  test_motion_spec spec;
  spec.root_rotation = "Zrotation Yrotation Xrotation";  // CMU's root order: the yaw is not first
  spec.frames = 300;
  const motion m = test_motion(spec);
  const body_roles roles = find_body_roles(m.skeleton);
  auto t = reroot_transform_at(m, 0, roles, axis::y);
  ASSERT_TRUE(t);
  motion r = m;
  ASSERT_TRUE(apply_reroot(r, *t, 0, r.num_frames));
  expect_rigidly_moved(m, r, *t);
  // The source angles move at most ~170 * 0.4 / 30 = 2.3 deg per frame; a flipped solution would
  // jump by about 180 degrees.
  double worst = 0.0;
  for (std::size_t f = 1; f < r.num_frames; ++f) {
    for (std::size_t c = 3; c < 6; ++c) worst = std::max(worst, std::abs(r.frame(f)[c] - r.frame(f - 1)[c]));
  }
  EXPECT_LT(worst, 30.0);
}

TEST(reroot, refuses_a_root_whose_channels_cannot_turn_and_changes_nothing) {
  test_motion_spec spec;
  spec.root_rotation = "Xrotation Zrotation";
  const motion m = test_motion(spec);
  const body_roles roles = find_body_roles(m.skeleton);
  auto t = reroot_transform_at(m, 0, roles, axis::y);
  ASSERT_TRUE(t);
  ASSERT_GT(std::abs(t->yaw_deg), 1e-6);
  motion r = m;
  const status s = apply_reroot(r, *t, 0, r.num_frames);
  ASSERT_FALSE(s);
  EXPECT_EQ(s.error().code, error_code::usage);
  EXPECT_NE(s.error().message.find("Xrotation Zrotation"), std::string::npos) << s.error().message;
  EXPECT_EQ(r.values, m.values);
}

TEST(reroot, facing_of_a_known_pose) {
  // All rotations zero: the test dancer's left hip is at +X, so it faces +Z; turned by 90 degrees
  // about Y it faces +X.
  test_motion_spec spec;
  spec.frames = 2;
  motion m = test_motion(spec);
  for (double& v : m.values) v = 0.0;
  const body_roles roles = find_body_roles(m.skeleton);
  auto f = facing_at(m, 0, roles, axis::y);
  ASSERT_TRUE(f);
  EXPECT_NEAR((*f)[2], 1.0, 1e-12);
  m.frame(1)[5] = 90.0;  // Yrotation is the root's last rotation channel in the default order ZXY
  f = facing_at(m, 1, roles, axis::y);
  ASSERT_TRUE(f);
  EXPECT_NEAR((*f)[0], 1.0, 1e-12);
  auto t = reroot_transform_at(m, 1, roles, axis::y);
  ASSERT_TRUE(t);
  EXPECT_NEAR(t->yaw_deg, -90.0, 1e-9);
  EXPECT_FALSE(facing_at(m, 2, roles, axis::y));
}

}  // namespace
}  // namespace dancecut
