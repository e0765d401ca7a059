// The synthetic choreography (choreography.h): units of 2, 4 or 8 counts tile the phrases and
// every phrase start is a unit start; a plan is a function of its seed; each unit's `changes` is
// what differs from the unit before; the wide families change exactly one kind at a unit start
// inside a phrase and the classic one always the arm figure; names round-trip; bad options are
// refused; the generator is SplitMix64.
#include "dancecut/synth/choreography.h"

#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace dancecut {
namespace {

TEST(plan_choreography, units_tile_the_phrases_and_follow_the_seed) {
  for (move_family fam : {move_family::classic, move_family::wide, move_family::wide_b}) {
    for (std::uint64_t seed = 1; seed <= 20; ++seed) {
      choreography_options o;
      o.num_phrases = 6;
      o.seed = seed;
      o.family = fam;
      result<choreography> c = plan_choreography(o);
      ASSERT_TRUE(c) << c.error().describe();
      EXPECT_EQ(c->num_counts, 48);
      int at = 0;
      std::set<int> starts;
      for (const synth_unit& u : c->units) {
        EXPECT_EQ(u.first_count, at);
        EXPECT_TRUE(u.num_counts == 2 || u.num_counts == 4 || u.num_counts == 8) << u.num_counts;
        // A unit never crosses a phrase start.
        EXPECT_EQ(u.first_count / 8, (u.first_count + u.num_counts - 1) / 8) << u.first_count;
        starts.insert(u.first_count);
        at += u.num_counts;
      }
      EXPECT_EQ(at, c->num_counts);
      for (int p = 0; p < 48; p += 8) EXPECT_TRUE(starts.count(p)) << "phrase start " << p;
      const std::vector<std::int64_t> b = c->boundary_counts();
      ASSERT_EQ(b.size(), c->units.size() + 1);
      EXPECT_EQ(b.back(), 48);
      // The same seed, the same plan.
      result<choreography> again = plan_choreography(o);
      ASSERT_TRUE(again);
      ASSERT_EQ(again->units.size(), c->units.size());
      for (std::size_t i = 0; i < c->units.size(); ++i) {
        EXPECT_EQ(again->units[i].arms, c->units[i].arms);
        EXPECT_EQ(again->units[i].feet, c->units[i].feet);
        EXPECT_EQ(again->units[i].num_counts, c->units[i].num_counts);
      }
    }
  }
}

TEST(plan_choreography, changes_say_what_differs_from_the_unit_before) {
  for (move_family fam : {move_family::classic, move_family::wide, move_family::wide_b}) {
    choreography_options o;
    o.num_phrases = 20;
    o.seed = 5;
    o.family = fam;
    result<choreography> c = plan_choreography(o);
    ASSERT_TRUE(c);
    EXPECT_EQ(c->units[0].changes, 0u);
    for (std::size_t i = 1; i < c->units.size(); ++i) {
      const synth_unit& u = c->units[i];
      EXPECT_EQ(u.changes, unit_changes(c->units[i - 1], u)) << i;
      EXPECT_EQ(u.symmetry_switch, is_symmetric(u.arms) != is_symmetric(c->units[i - 1].arms)) << i;
      if (u.first_count % 8 == 0) continue;  // a phrase start: rule 1 cuts it whatever changes
      if (fam == move_family::classic) {
        EXPECT_NE(u.arms, c->units[i - 1].arms) << "the classic dancer changes the arms at " << u.first_count;
      } else {
        EXPECT_EQ(std::popcount(u.changes), 1) << change_names(u.changes) << " at " << u.first_count;
      }
    }
  }
}

// The plans of seeds 1..n of a family, 8 phrases each (an empty list when one fails to plan).
std::vector<choreography> plans(move_family fam, int n) {
  std::vector<choreography> out;
  for (int seed = 1; seed <= n; ++seed) {
    choreography_options o;
    o.num_phrases = 8;
    o.seed = static_cast<std::uint64_t>(seed);
    o.family = fam;
    result<choreography> c = plan_choreography(o);
    EXPECT_TRUE(c) << move_family_name(fam) << " seed " << seed;
    if (!c) return {};
    out.push_back(std::move(*c));
  }
  return out;
}

// The tuning family's own held poses: the wide family draws both (at phrase starts and as a
// change inside a phrase), the other families neither; the T is symmetric, the forward point not,
// and the changes between them say so.
TEST(plan_choreography, wide_family_draws_its_held_poses) {
  EXPECT_TRUE(is_symmetric(arm_pattern::arms_out_hold));
  EXPECT_FALSE(is_symmetric(arm_pattern::forward_point_hold));
  for (move_family fam : {move_family::classic, move_family::wide, move_family::wide_b}) {
    int at_phrase_start[2] = {0, 0}, inside[2] = {0, 0};
    for (const choreography& c : plans(fam, 20)) {
      for (const synth_unit& u : c.units) {
        const int i = u.arms == arm_pattern::arms_out_hold        ? 0
                      : u.arms == arm_pattern::forward_point_hold ? 1
                                                                  : -1;
        if (i < 0) continue;
        ++(u.first_count % 8 == 0 ? at_phrase_start : inside)[i];
      }
    }
    const std::string name(move_family_name(fam));
    if (fam == move_family::wide) {
      for (int i = 0; i < 2; ++i) {
        EXPECT_GE(at_phrase_start[i], 1) << name << " pose " << i;
        EXPECT_GE(inside[i], 1) << name << " pose " << i;
      }
    } else {
      EXPECT_EQ(at_phrase_start[0] + at_phrase_start[1] + inside[0] + inside[1], 0) << name;
    }
  }
  synth_unit t, point;
  t.arms = arm_pattern::arms_out_hold;
  point.arms = arm_pattern::forward_point_hold;
  EXPECT_EQ(unit_changes(t, point), static_cast<std::uint32_t>(change_symmetry));
  synth_unit other_side = point;
  other_side.lead_side = 1 - point.lead_side;
  EXPECT_EQ(unit_changes(point, other_side), static_cast<std::uint32_t>(change_figure));
  synth_unit pumps = t;
  pumps.arms = arm_pattern::symmetric_pumps;
  EXPECT_EQ(unit_changes(t, pumps), static_cast<std::uint32_t>(change_figure));
}

// The tuning family's close figure pair (2026-12-24 night): the swaying forward point is drawn in
// wide only, at phrase starts and as a change inside a phrase, also right after the held forward
// point (the pair whose wrists stay nearest), and is asymmetric like it.
TEST(plan_choreography, wide_family_draws_the_swaying_forward_point) {
  EXPECT_FALSE(is_symmetric(arm_pattern::forward_point_sway));
  EXPECT_EQ(arm_pattern_name(arm_pattern::forward_point_sway), "forward_point_sway");
  for (move_family fam : {move_family::classic, move_family::wide, move_family::wide_b}) {
    int drawn = 0, after_hold = 0;
    for (const choreography& c : plans(fam, 40)) {
      for (std::size_t i = 0; i < c.units.size(); ++i) {
        if (c.units[i].arms != arm_pattern::forward_point_sway) continue;
        ++drawn;
        if (i > 0 && c.units[i - 1].arms == arm_pattern::forward_point_hold &&
            c.units[i].changes == change_figure)
          ++after_hold;
      }
    }
    const std::string name(move_family_name(fam));
    if (fam == move_family::wide) {
      EXPECT_GE(drawn, 10) << name;
      EXPECT_GE(after_hold, 2) << name;
    } else {
      EXPECT_EQ(drawn, 0) << name;
    }
  }
}

TEST(choreography_names, round_trip_and_describe) {
  EXPECT_EQ(change_names(0), "none");
  EXPECT_EQ(change_names(change_feet | change_level), "feet,level");
  for (std::size_t k = 0; k < k_num_change_kinds; ++k) EXPECT_FALSE(change_kind_name(1u << k).empty());
  for (move_family f : {move_family::classic, move_family::wide, move_family::wide_b})
    EXPECT_EQ(move_family_from_name(move_family_name(f)), f);
  EXPECT_FALSE(move_family_from_name("salsa").has_value());
  EXPECT_TRUE(is_symmetric(arm_pattern::claps));
  EXPECT_FALSE(is_symmetric(arm_pattern::one_arm_wave));
  EXPECT_EQ(landing_period_counts(foot_rhythm::every_other_count), 2);
  EXPECT_EQ(landing_period_counts(foot_rhythm::hold), 0);
  EXPECT_EQ(landing_period_counts(foot_rhythm::syncopated), 1);
  EXPECT_EQ(isolation_name(isolation::hip_sway), "hip_sway");
  EXPECT_FALSE(travel_name(travel_dir::left).empty());
}

TEST(plan_choreography, refuses_bad_options) {
  choreography_options o;
  o.num_phrases = 0;
  EXPECT_FALSE(plan_choreography(o));
  o.num_phrases = 2;
  o.symmetry_switch_probability = 1.5;
  result<choreography> c = plan_choreography(o);
  ASSERT_FALSE(c);
  EXPECT_EQ(c.error().code, error_code::value);
}

TEST(synth_rng, is_splitmix64) {
  // SplitMix64's published first output for seed 0 (Vigna's reference splitmix64.c).
  synth_rng r(0);
  EXPECT_EQ(r.next_u64(), 0xe220a8397b1dcdafull);
  synth_rng u(42);
  for (int i = 0; i < 1000; ++i) {
    const double x = u.uniform();
    EXPECT_GE(x, 0.0);
    EXPECT_LT(x, 1.0);
    const int b = u.below(7);
    EXPECT_GE(b, 0);
    EXPECT_LT(b, 7);
  }
}

}  // namespace
}  // namespace dancecut
