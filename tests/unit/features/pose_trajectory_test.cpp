// Pose trajectories on the count phase (features/pose_trajectory.h) on hand-made signals whose
// figures and step patterns are known: a repeating figure is no change, a new figure is.
#include "dancecut/features/pose_trajectory.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <numbers>

namespace dancecut {
namespace {

using Eigen::Vector3d;

constexpr double k_pi = std::numbers::pi;
constexpr double k_fps = 100.0, k_bpm = 120.0;  // 50 frames a count
constexpr int k_counts = 34;

// A take of k_counts counts from t = 0: wrists and toe heights as functions of the count phase u.
struct take {
  feature_set f;
  count_grid grid;
};

take make_take(const std::function<Vector3d(double)>& wrist, const std::function<double(double)>& toe) {
  feature_set f;
  f.frame_time_s = 1.0 / k_fps;
  f.num_frames = static_cast<std::size_t>(k_counts * 50 + 1);
  for (std::size_t i = 0; i < f.num_frames; ++i) {
    const double u = static_cast<double>(i) / 50.0;
    f.left_wrist_body_leg.push_back(wrist(u));
    f.right_wrist_body_leg.push_back(-wrist(u));
    f.left_foot.height_leg.push_back(toe(u));
    f.right_foot.height_leg.push_back(0.0);
  }
  auto g = count_grid::from_tempo(k_bpm, 0.0, f.frame_time_s, f.num_frames);
  EXPECT_TRUE(g);
  return {f, *g};
}

Vector3d figure_a(double u) { return {0.3 * std::sin(k_pi * u), 0.3 * std::cos(k_pi * u), 0.0}; }
Vector3d figure_b(double u) { return {0.0, 0.3 * std::cos(k_pi * u), 0.3 * std::sin(k_pi * u)}; }
double no_steps(double) { return 0.0; }

TEST(pose_trajectory, new_figure_of_the_same_period_is_a_change_and_a_repeat_is_not) {
  const take t = make_take([](double u) { return u < 16.0 ? figure_a(u) : figure_b(u); }, no_steps);
  const pose_trajectory_changes c = pose_trajectory_change(t.f, t.grid);
  ASSERT_EQ(c.arm_change_leg.size(), t.grid.size());
  // The two figures differ by about 0.3 leg lengths RMS per wrist: the change at count 16 shows it.
  EXPECT_GT(c.arm_change_leg[16], 0.25);
  for (std::size_t k = 2; k <= 14; ++k) EXPECT_LT(c.arm_change_leg[k], 1e-3) << "count " << k;
  for (std::size_t k = 18; k <= 31; ++k) EXPECT_LT(c.arm_change_leg[k], 1e-3) << "count " << k;
  // Within one window of the grid's ends nothing is compared.
  EXPECT_EQ(c.arm_change_leg[0], 0.0);
  EXPECT_EQ(c.arm_change_leg[1], 0.0);
  EXPECT_EQ(c.arm_change_leg[33], 0.0);
}

TEST(pose_trajectory, a_four_count_figure_repeats_and_is_no_change) {
  // Period 4 counts: the 2 counts after k differ from the 2 before but equal the 2 before those.
  const take t =
      make_take([](double u) { return Vector3d(0.3 * std::sin(k_pi * u / 2.0), 0.1, 0.0); }, no_steps);
  const pose_trajectory_changes c = pose_trajectory_change(t.f, t.grid);
  EXPECT_GT(c.arm_change_leg[2], 0.2) << "without 4 counts before it, a 4-count figure is new";
  for (std::size_t k = 4; k <= 31; ++k) EXPECT_LT(c.arm_change_leg[k], 1e-3) << "count " << k;
}

TEST(pose_trajectory, new_step_pattern_under_the_same_arms_is_a_foot_change) {
  // A step lifting the toe 0.1 leg lengths late in every count, then only in every other count.
  const auto toe = [](double u) {
    const double phase = u - std::floor(u);
    const bool stepping = u < 16.0 || static_cast<int>(std::floor(u)) % 2 == 1;
    return stepping && phase > 0.5 ? 0.1 * std::sin(2.0 * k_pi * (phase - 0.5)) : 0.0;
  };
  const take t = make_take(figure_a, toe);
  const pose_trajectory_changes c = pose_trajectory_change(t.f, t.grid);
  double near = 0.0;
  for (std::size_t k = 15; k <= 17; ++k) near = std::max(near, c.foot_change_leg[k]);
  EXPECT_GT(near, 0.03);
  for (std::size_t k = 3; k <= 13; ++k) EXPECT_LT(c.foot_change_leg[k], 1e-3) << "count " << k;
  for (std::size_t k = 20; k <= 31; ++k) EXPECT_LT(c.foot_change_leg[k], 1e-3) << "count " << k;
  // The arms did not change.
  for (std::size_t k = 2; k <= 31; ++k) EXPECT_LT(c.arm_change_leg[k], 1e-3) << "count " << k;
}

TEST(pose_trajectory, which_foot_steps_does_not_matter) {
  // Steps alternating feet (left on even counts, right on odd) are the same pattern every count.
  take t = make_take(figure_a, no_steps);
  for (std::size_t i = 0; i < t.f.num_frames; ++i) {
    const double u = static_cast<double>(i) / 50.0;
    const double phase = u - std::floor(u);
    const double lift = phase > 0.5 ? 0.1 * std::sin(2.0 * k_pi * (phase - 0.5)) : 0.0;
    const bool left = static_cast<int>(std::floor(u)) % 2 == 0;
    t.f.left_foot.height_leg[i] = left ? lift : 0.0;
    t.f.right_foot.height_leg[i] = left ? 0.0 : lift;
  }
  const pose_trajectory_changes c = pose_trajectory_change(t.f, t.grid);
  for (std::size_t k = 2; k <= 31; ++k) EXPECT_LT(c.foot_change_leg[k], 1e-3) << "count " << k;
}

TEST(pose_trajectory, a_hold_after_stepping_changes_the_highest_toe) {
  // Steps landing on every count up to count 15 (lifting the toe 0.1 leg lengths over the half
  // count before), then a hold from count 16.
  const auto toe = [](double u) {
    const double phase = u - std::floor(u);
    return u < 15.0 && phase > 0.5 ? 0.1 * std::sin(2.0 * k_pi * (phase - 0.5)) : 0.0;
  };
  const take t = make_take(figure_a, toe);
  const pose_trajectory_changes c = pose_trajectory_change(t.f, t.grid);
  ASSERT_EQ(c.foot_lift_change_leg.size(), t.grid.size());
  // The samples start half a count before the count: the last lift (counts 14.5-15) falls in the
  // window before count 16, the hold in the windows after it.
  EXPECT_NEAR(c.foot_lift_change_leg[16], 0.1, 0.01);
  for (std::size_t k = 3; k <= 14; ++k) EXPECT_LT(c.foot_lift_change_leg[k], 1e-3) << "count " << k;
  for (std::size_t k = 18; k <= 31; ++k) EXPECT_LT(c.foot_lift_change_leg[k], 1e-3) << "count " << k;
  // A window reaching before count 0 (the still lead-in) is not compared.
  EXPECT_EQ(c.foot_lift_change_leg[2], 0.0);
}

TEST(pose_trajectory, a_held_pose_after_a_moving_arm_changes_the_wrist_path) {
  // figure_a moves each wrist around a circle of radius 0.3 over 2 counts (0.3 pi leg lengths a
  // count); from count 16 the arms hold where they are.
  const take t = make_take([](double u) { return figure_a(std::min(u, 16.0)); }, no_steps);
  const pose_trajectory_changes c = pose_trajectory_change(t.f, t.grid);
  ASSERT_EQ(c.arm_motion_change_leg.size(), t.grid.size());
  // Sampled at eighth counts the path is the polygon's: 16 chords of 2 * 0.3 * sin(pi / 16).
  const double per_count = 16.0 * 2.0 * 0.3 * std::sin(k_pi / 16.0) * 15.0 / 16.0 / 2.0;
  EXPECT_NEAR(c.arm_motion_change_leg[16], per_count, 0.02);
  for (std::size_t k = 2; k <= 14; ++k) EXPECT_LT(c.arm_motion_change_leg[k], 1e-3) << "count " << k;
  for (std::size_t k = 18; k <= 31; ++k) EXPECT_LT(c.arm_motion_change_leg[k], 1e-3) << "count " << k;
}

}  // namespace
}  // namespace dancecut
