// Foot contact (foot_contact.h): toe kinematics in leg lengths, landings when the speed falls and take-offs
// when the acceleration rises and the toe lifts, and what is not a landing or a take-off.
#include "dancecut/features/foot_contact.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cstdint>
#include <vector>

namespace dancecut {
namespace {

using Eigen::Vector3d;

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
  contact_case c{
      {0.1, 0.1, 1.0, 1.5, 1.0, 0.2, 0.1}, {0, 0, 20, 5, -10, -15, 0}, {0, 0, 0.01, 0.02, 0.01, 0, 0}};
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
  contact_case c{{0.1, 2.0, 1.0, 0.1, 1.0, 2.0, 0.2, 0.1},
                 {0, 30, -10, -20, 20, 10, -30, 0},
                 {0, 0.1, 0.25, 0.3, 0.25, 0.1, 0.0, 0.0}};
  std::vector<std::uint8_t> contact(8);
  const auto ev = detect_contacts(c.speed, c.accel, c.height, t, contact);
  EXPECT_EQ(ev.takeoffs, (std::vector<std::size_t>{1}));
  EXPECT_EQ(ev.landings, (std::vector<std::size_t>{6}));
}

TEST(foot_contact, a_toe_that_slides_on_as_it_lands_lands_at_its_touchdown) {
  // The toe comes down to the floor at frame 4 still moving (1.5 leg/s) and slows under the
  // landing speed only at frame 7 (a toe sliding on after a jump; or joint jitter).
  contact_case c{{0.1, 2.0, 2.0, 2.0, 1.5, 1.2, 0.8, 0.3, 0.1},
                 {0, 30, 0, -5, -10, -10, -10, -10, 0},
                 {0, 0.1, 0.2, 0.1, 0.01, 0.0, 0.0, 0.0, 0.0}};
  std::vector<std::uint8_t> contact(9);
  contact_thresholds t{0.5, 8.0, 0.06};
  EXPECT_EQ(detect_contacts(c.speed, c.accel, c.height, t, contact).landings, (std::vector<std::size_t>{7}));
  t.touchdown_height_leg = 0.02;  // the landing pattern's detector (segment_options::landing_pattern_*)
  const auto ev = detect_contacts(c.speed, c.accel, c.height, t, contact);
  EXPECT_EQ(ev.takeoffs, (std::vector<std::size_t>{1}));
  EXPECT_EQ(ev.landings, (std::vector<std::size_t>{4}));
  EXPECT_EQ(contact, (std::vector<std::uint8_t>{1, 0, 0, 0, 1, 1, 1, 1, 1}));
  // Off (0), a toe under the floor percentile (negative height) is no touchdown.
  t.touchdown_height_leg = 0.0;
  c.height[2] = -0.01;
  EXPECT_EQ(detect_contacts(c.speed, c.accel, c.height, t, contact).landings, (std::vector<std::size_t>{7}));
}

}  // namespace
}  // namespace dancecut
