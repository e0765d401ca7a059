// The feature kernels on tiny hand-made signals.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "dancecut/features/elbow_angle.h"
#include "dancecut/features/foot_contact.h"
#include "dancecut/features/signal.h"
#include "dancecut/features/symmetry.h"
#include "dancecut/features/weight_effort.h"

namespace dancecut {
namespace {

using Eigen::Vector3d;
using u8s = std::vector<std::uint8_t>;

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

TEST(symmetry, states_compare_the_difference_with_the_threshold) {
  const std::vector<double> l = {90, 90, 90, 120, 150};
  const std::vector<double> r = {90, 100, 119.9, 90, 90};
  u8s out(5);
  symmetry_states(l, r, 30.0, out);
  EXPECT_EQ(out, (u8s{1, 1, 1, 0, 0}));
}

u8s runs(std::initializer_list<std::pair<int, int>> spec) {
  u8s v;
  for (auto [state, len] : spec) v.insert(v.end(), static_cast<std::size_t>(len), static_cast<std::uint8_t>(state));
  return v;
}

TEST(symmetry, a_lone_glitch_takes_the_state_around_it) {
  const u8s in = runs({{1, 10}, {0, 2}, {1, 10}});
  u8s out(in.size());
  clean_short_runs(in, 7, out);
  EXPECT_EQ(out, runs({{1, 22}}));
}

TEST(symmetry, runs_of_exactly_alpha_frames_are_kept) {
  const u8s in = runs({{1, 7}, {0, 7}, {1, 7}});
  u8s out(in.size());
  clean_short_runs(in, 7, out);
  EXPECT_EQ(out, in);
  clean_short_runs(in, 8, out);  // now all three are short: the earliest shortest flips first
  EXPECT_EQ(out, runs({{0, 21}}));
}

TEST(symmetry, shortest_run_is_cleaned_first) {
  // B3 and A2 are both short; A2 (shorter) flips first and joins B3 and B10, so B3 survives as
  // part of a long run. A left-to-right pass would have flipped B3 first instead.
  const u8s in = runs({{1, 10}, {0, 3}, {1, 2}, {0, 10}});
  u8s out(in.size());
  clean_short_runs(in, 4, out);
  EXPECT_EQ(out, runs({{1, 10}, {0, 15}}));
}

TEST(symmetry, alternating_noise_is_absorbed_and_edges_are_cleaned) {
  const u8s in = runs({{0, 2}, {1, 12}, {0, 1}, {1, 1}, {0, 1}, {1, 1}, {0, 12}});
  u8s out(in.size());
  clean_short_runs(in, 7, out);
  const auto sw = state_switches(out);
  ASSERT_EQ(sw.size(), 1u);
  EXPECT_EQ(out.front(), 1);  // the short leading run took the state after it
  EXPECT_EQ(out.back(), 0);
  EXPECT_GE(sw[0], 14u);
  EXPECT_LE(sw[0], 18u);
}

TEST(symmetry, in_place_and_switches) {
  u8s v = runs({{0, 8}, {1, 8}, {0, 8}});
  clean_short_runs(v, 7, v);
  EXPECT_EQ(state_switches(v), (std::vector<std::size_t>{8, 16}));
  EXPECT_TRUE(state_switches(u8s{}).empty());
}

TEST(signal, gaussian_keeps_constants_and_spreads_an_impulse_symmetrically) {
  std::vector<double> c(50, 3.0), out(50);
  gaussian_smooth(c, 4.0, out);
  for (double v : out) EXPECT_NEAR(v, 3.0, 1e-12);
  std::vector<double> imp(41, 0.0);
  imp[20] = 1.0;
  std::vector<double> o2(41);
  gaussian_smooth(imp, 2.0, o2);
  EXPECT_NEAR(o2[18], o2[22], 1e-15);
  EXPECT_GT(o2[20], o2[19]);
  double sum = 0;
  for (double v : o2) sum += v;
  EXPECT_NEAR(sum, 1.0, 1e-3);
}

TEST(signal, derivative_of_a_line) {
  std::vector<double> x = {0, 2, 4, 6}, d(4);
  derivative(x, 0.5, d);
  for (double v : d) EXPECT_NEAR(v, 4.0, 1e-12);
}

TEST(signal, local_minima_window_and_plateaus) {
  const std::vector<double> x = {5, 4, 3, 4, 5, 1, 5, 5, 2, 2, 5};
  EXPECT_EQ(local_minima(x, 1), (std::vector<std::size_t>{2, 5, 8}));
  EXPECT_EQ(local_minima(x, 3), (std::vector<std::size_t>{5}));  // 8 is within 3 of the deeper 5
  EXPECT_TRUE(local_minima(std::vector<double>(10, 1.0), 2).empty());
}

TEST(signal, percentile_interpolates_and_skips_nan) {
  const std::vector<double> x = {4, 1, std::nan(""), 3, 2};
  EXPECT_DOUBLE_EQ(percentile(x, 0), 1.0);
  EXPECT_DOUBLE_EQ(percentile(x, 100), 4.0);
  EXPECT_DOUBLE_EQ(percentile(x, 50), 2.5);
  EXPECT_TRUE(std::isnan(percentile(std::vector<double>{}, 50)));
}

TEST(foot_contact, toe_kinematics_in_leg_lengths) {
  // The toe moves 2 units per second along x at height 3 over a floor at 1; leg length 2.
  std::vector<Vector3d> toe;
  for (int i = 0; i < 10; ++i) toe.emplace_back(0.1 * i, 3.0, 0.0);
  std::vector<double> sp(10), ac(10), ht(10);
  toe_kinematics(toe, 0.05, 2.0, 1, 1.0, 0.0, sp, ac, ht);
  for (int i = 0; i < 10; ++i) {
    EXPECT_NEAR(sp[static_cast<std::size_t>(i)], 1.0, 1e-9);
    EXPECT_NEAR(ac[static_cast<std::size_t>(i)], 0.0, 1e-6);
    EXPECT_NEAR(ht[static_cast<std::size_t>(i)], 1.0, 1e-12);
  }
}

struct contact_case {
  std::vector<double> speed, accel, height;
};

TEST(foot_contact, landing_when_speed_falls_takeoff_when_accel_rises_and_toe_lifts) {
  const contact_thresholds t{0.5, 8.0, 0.06};
  // planted (0-2), speeds up (3: accel 20) and lifts (4-6), slows and lands (7), planted.
  contact_case c{{0.1, 0.1, 0.1, 1.0, 2.0, 2.0, 1.0, 0.2, 0.1, 0.1},
                 {0, 0, 0, 20, 10, 0, -20, -10, 0, 0},
                 {0, 0, 0, 0.02, 0.1, 0.12, 0.05, 0.0, 0, 0}};
  std::vector<std::uint8_t> contact(10);
  const auto ev = detect_contacts(c.speed, c.accel, c.height, t, contact);
  EXPECT_EQ(ev.takeoffs, (std::vector<std::size_t>{3}));
  EXPECT_EQ(ev.landings, (std::vector<std::size_t>{7}));
  EXPECT_EQ(contact, (std::vector<std::uint8_t>{1, 1, 1, 0, 0, 0, 0, 1, 1, 1}));
}

TEST(foot_contact, a_takeoff_that_never_lifts_the_toe_is_not_one) {
  const contact_thresholds t{0.5, 8.0, 0.06};
  // A quick pivot: the toe accelerates but stays on the floor, then slows: no take-off, no landing.
  contact_case c{{0.1, 0.1, 1.0, 1.5, 1.0, 0.2, 0.1}, {0, 0, 20, 5, -10, -15, 0}, {0, 0, 0.01, 0.02, 0.01, 0, 0}};
  std::vector<std::uint8_t> contact(7);
  const auto ev = detect_contacts(c.speed, c.accel, c.height, t, contact);
  EXPECT_TRUE(ev.takeoffs.empty());
  EXPECT_TRUE(ev.landings.empty());
  for (auto v : contact) EXPECT_EQ(v, 1);
}

TEST(foot_contact, a_foot_starting_in_the_air_lands_once) {
  const contact_thresholds t{0.5, 8.0, 0.06};
  contact_case c{{2.0, 1.5, 0.4, 0.1}, {0, -10, -20, 0}, {0.3, 0.1, 0.0, 0.0}};
  std::vector<std::uint8_t> contact(4);
  const auto ev = detect_contacts(c.speed, c.accel, c.height, t, contact);
  EXPECT_EQ(ev.landings, (std::vector<std::size_t>{2}));
  EXPECT_EQ(contact, (std::vector<std::uint8_t>{0, 0, 1, 1}));
}

TEST(foot_contact, the_top_of_a_jump_is_not_a_landing) {
  const contact_thresholds t{0.5, 8.0, 0.06, 0.15};
  // Up (0.3 leg high), stops at the top (speed 0.1), comes down and lands at frame 6.
  contact_case c{{0.1, 2.0, 1.0, 0.1, 1.0, 2.0, 0.2, 0.1}, {0, 30, -10, -20, 20, 10, -30, 0},
                 {0, 0.1, 0.25, 0.3, 0.25, 0.1, 0.0, 0.0}};
  std::vector<std::uint8_t> contact(8);
  const auto ev = detect_contacts(c.speed, c.accel, c.height, t, contact);
  EXPECT_EQ(ev.takeoffs, (std::vector<std::size_t>{1}));
  EXPECT_EQ(ev.landings, (std::vector<std::size_t>{6}));
}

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
