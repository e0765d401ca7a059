#include "dancecut/synth/dancer.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>
#include <string>

#include "dancecut/bvh/reader.h"
#include "dancecut/bvh/writer.h"
#include "dancecut/core/time.h"
#include "dancecut/eval/truth.h"
#include "dancecut/skeleton/body.h"
#include "dancecut/skeleton/forward_kinematics.h"
#include "dancecut/skeleton/motion_check.h"
#include "dancecut/synth/perfume_skeleton.h"
#include "test_support.h"

namespace dancecut {
namespace {

double elbow_angle_deg(const poses& p, std::size_t f, int shoulder, int elbow, int wrist) {
  const Eigen::Vector3d a =
      p.position(f, static_cast<std::size_t>(shoulder)) - p.position(f, static_cast<std::size_t>(elbow));
  const Eigen::Vector3d b =
      p.position(f, static_cast<std::size_t>(wrist)) - p.position(f, static_cast<std::size_t>(elbow));
  return std::atan2(a.cross(b).norm(), a.dot(b)) * 180.0 / 3.14159265358979323846;
}

synth_options short_dance(std::uint64_t seed) {
  synth_options o;
  o.bpm = 120.0;
  o.fps = 40.0;
  o.start_s = 1.5;
  o.choreography.num_phrases = 3;
  o.choreography.seed = seed;
  return o;
}

TEST(synth, deterministic_from_seed) {
  const auto a = synthesize_dance(short_dance(7));
  const auto b = synthesize_dance(short_dance(7));
  const auto c = synthesize_dance(short_dance(8));
  ASSERT_TRUE(a && b && c);
  EXPECT_EQ(a->dance.values, b->dance.values);
  EXPECT_EQ(a->boundary_counts, b->boundary_counts);
  EXPECT_NE(a->dance.values, c->dance.values);
}

TEST(synth, timeline_and_truth) {
  const synth_options o = short_dance(3);
  const auto d = synthesize_dance(o);
  ASSERT_TRUE(d) << d.error().describe();
  const double beat = 0.5;
  // Ends half a beat after the last count (24): 1.5 + 24.5 * 0.5 = 13.75 s -> frames 0..550.
  EXPECT_EQ(d->dance.num_frames, 551u);
  EXPECT_DOUBLE_EQ(d->dance.frame_time_s, 0.025);
  ASSERT_EQ(d->count_times_s.size(), 25u);
  EXPECT_DOUBLE_EQ(d->count_times_s[4], 1.5 + 4 * beat);
  // Every phrase start is a boundary; units are 2, 4 or 8 counts.
  const std::set<std::int64_t> b(d->boundary_counts.begin(), d->boundary_counts.end());
  for (int k = 0; k <= 24; k += 8) EXPECT_TRUE(b.count(k)) << k;
  for (const synth_unit& u : d->plan.units) {
    EXPECT_TRUE(u.num_counts == 2 || u.num_counts == 4 || u.num_counts == 8);
    EXPECT_EQ(u.first_count / 8, (u.first_count + u.num_counts - 1) / 8) << "a unit crosses a phrase";
  }
  // Inside phrases, with the default probabilities, every boundary changes the foot period.
  for (std::size_t i = 1; i < d->plan.units.size(); ++i) {
    if (d->plan.units[i].first_count % 8 != 0) {
      EXPECT_TRUE(d->plan.units[i].rhythm_change);
    }
  }
  // The truth text parses back to the same counts.
  const auto t = parse_truth(truth_text(*d, o), "synth");
  ASSERT_TRUE(t) << t.error().describe();
  ASSERT_EQ(t->entries.size(), d->boundary_counts.size());
  for (std::size_t i = 0; i < t->entries.size(); ++i) EXPECT_EQ(t->entries[i].count, d->boundary_counts[i]);
  const auto tt = parse_truth(truth_times_text(*d), "synth-times");
  ASSERT_TRUE(tt);
  EXPECT_NEAR(tt->entries[1].time_s, d->boundary_times_s[1], 1e-6);
}

TEST(synth, rejects_bad_options) {
  synth_options o = short_dance(1);
  o.bpm = 20;
  auto d = synthesize_dance(o);
  ASSERT_FALSE(d);
  EXPECT_EQ(d.error().code, error_code::value);
  EXPECT_NE(d.error().message.find("bpm"), std::string::npos);
  o = short_dance(1);
  o.start_s = 0.2;  // less than a beat
  EXPECT_FALSE(synthesize_dance(o));
  o = short_dance(1);
  o.choreography.num_phrases = 0;
  EXPECT_FALSE(synthesize_dance(o));
}

// Reads the written BVH back and checks what forward kinematics shows.
TEST(synth, fk_visible_properties_after_round_trip) {
  const synth_options o = short_dance(11);
  const auto d = synthesize_dance(o);
  ASSERT_TRUE(d);
  const std::filesystem::path path = std::filesystem::temp_directory_path() / "dancecut_synth_test.bvh";
  ASSERT_TRUE(write_bvh_file(path, d->dance, {0, d->dance.num_frames}));
  const auto m = read_bvh_file(path);
  std::filesystem::remove(path);
  ASSERT_TRUE(m) << m.error().describe();
  ASSERT_EQ(m->num_frames, d->dance.num_frames);
  const auto p = forward_kinematics(*m);
  ASSERT_TRUE(p);
  const skeleton& s = m->skeleton;
  const int toe_end[2] = {s.find("LeftToe_End"), s.find("RightToe_End")};
  const int toe[2] = {s.find("LeftToe"), s.find("RightToe")};
  // Frame 0: the T-pose, every rotation zero, feet on the floor.
  for (std::size_t c = 3; c < s.num_channels(); ++c) EXPECT_EQ(m->frame(0)[c], 0.0);
  EXPECT_NEAR(p->position(0, static_cast<std::size_t>(toe_end[0])).y(), 0.0, 1e-6);
  // On every planned landing the toe tip is on the floor (y = 0) and the toe is still.
  const double ft = m->frame_time_s;
  int checked = 0;
  for (int f = 0; f < 2; ++f) {
    for (double t : d->landing_times_s[f]) {
      const std::int64_t fr = frame_at(t, ft);
      if (fr < 1 || fr + 1 >= static_cast<std::int64_t>(m->num_frames)) continue;
      const std::size_t k = static_cast<std::size_t>(fr);
      EXPECT_NEAR(p->position(k, static_cast<std::size_t>(toe_end[f])).y(), 0.0, 0.3)
          << "foot " << f << " t " << t;
      const double speed = (p->position(k + 1, static_cast<std::size_t>(toe[f])) -
                            p->position(k, static_cast<std::size_t>(toe[f])))
                               .norm() /
                           ft;
      EXPECT_LT(speed, 15.0) << "cm/s, foot " << f << " t " << t;
      ++checked;
    }
  }
  EXPECT_GT(checked, 5);
  // No toe goes below the floor; the lifted toe rises clearly above it at times.
  double lowest = 1e9, highest = -1e9;
  for (std::size_t k = 0; k < p->num_frames; ++k) {
    for (int f = 0; f < 2; ++f) {
      lowest = std::min(lowest, p->position(k, static_cast<std::size_t>(toe_end[f])).y());
      highest = std::max(highest, p->position(k, static_cast<std::size_t>(toe_end[f])).y());
    }
  }
  EXPECT_GT(lowest, -0.5);
  EXPECT_GT(highest, 5.0);
  // Elbow angles: equal in symmetric units, far apart in asymmetric ones (away from the cross-fades).
  const int ls = s.find("LeftShoulder"), le = s.find("LeftElbow"), lw = s.find("LeftWrist");
  const int rs = s.find("RightShoulder"), re = s.find("RightElbow"), rw = s.find("RightWrist");
  for (const synth_unit& u : d->plan.units) {
    for (double x = u.first_count + 0.3; x < u.first_count + u.num_counts - 0.3; x += 0.1) {
      const std::size_t k = static_cast<std::size_t>(frame_at(o.start_s + x * 0.5, ft));
      const double diff = std::fabs(elbow_angle_deg(*p, k, ls, le, lw) - elbow_angle_deg(*p, k, rs, re, rw));
      if (is_symmetric(u.arms)) {
        EXPECT_LT(diff, 0.5) << arm_pattern_name(u.arms) << " at count " << x;
      } else {
        EXPECT_GT(diff, 50.0) << arm_pattern_name(u.arms) << " at count " << x;
      }
    }
  }
}

// A jump is ballistic: between take-off and landing the body's centre of mass falls at standard
// gravity (frame-rate check's estimate, de Leva's masses), the landings stay on the counts, the
// take-offs half a count (at most 0.25 s) before them, and the feet clear the floor.
TEST(synth, jumps_fall_at_gravity_and_land_on_the_counts) {
  for (const double bpm : {90.0, 150.0}) {
    choreography plan;
    plan.num_counts = 8;
    synth_unit u;
    u.first_count = 0;
    u.num_counts = 8;
    u.feet = foot_rhythm::jumps;
    u.arms = arm_pattern::held_v;  // the arms still: only the jump moves the body up and down
    plan.units.push_back(u);
    synth_options o = short_dance(1);
    o.bpm = bpm;
    o.fps = 120.0;
    const auto d = render_dance(o, plan);
    ASSERT_TRUE(d) << d.error().describe();
    const motion& m = d->dance;
    const auto p = forward_kinematics(m);
    ASSERT_TRUE(p);
    const auto toe = static_cast<std::size_t>(m.skeleton.find("LeftToe_End"));
    const body_roles roles = find_body_roles(m);
    const body_measures body = measure_body(m, roles);
    const double beat = 60.0 / bpm, ft = m.frame_time_s;
    const double flight = std::min(0.5 * beat, 0.25);
    ASSERT_EQ(d->landing_times_s[0].size(), 4u);  // counts 0, 2, 4, 6
    for (std::size_t i = 0; i < 4; ++i) {
      const double land = d->landing_times_s[0][i];
      EXPECT_NEAR(land, o.start_s + 2.0 * static_cast<double>(i) * beat, 1e-9);
      const auto lift_f = static_cast<std::size_t>(frame_at(land - flight, ft));
      const auto land_f = static_cast<std::size_t>(frame_at(land, ft));
      EXPECT_NEAR(p->position(lift_f, toe).y(), 0.0, 0.5) << "on the floor at take-off";
      EXPECT_NEAR(p->position(land_f, toe).y(), 0.0, 0.5) << "on the floor at landing";
      double top = 0.0;
      for (std::size_t k = lift_f; k <= land_f; ++k) top = std::max(top, p->position(k, toe).y());
      EXPECT_GT(top, 11.0) << "the toes clear the landing rule's 0.15 leg";
      // The frames in the air alone: every downward acceleration of the centre is 1 g.
      motion air = m;
      const std::size_t ch = m.skeleton.num_channels(), n = land_f - lift_f - 1;
      air.values.assign(m.values.begin() + static_cast<std::ptrdiff_t>((lift_f + 1) * ch),
                        m.values.begin() + static_cast<std::ptrdiff_t>((land_f)*ch));
      air.num_frames = n;
      const frame_rate_check c = check_frame_rate(air, roles, body);
      ASSERT_TRUE(c.measured);
      EXPECT_NEAR(c.centre_fall_p99_g, 1.0, 0.1) << bpm << " BPM, jump " << i;
    }
  }
}

// The tuning family's held poses (arms_out_hold, forward_point_hold) on the planner's own dances,
// noise off: after the cross-fade into the unit (k_blend_counts, 0.2 count, in dancer.cpp) and
// before the one out of it, the wrists keep their place in the chest's frame (the collar's: turns,
// travel, the groove and a chest twist move the chest, not the arm's pose) within 0.01 leg
// lengths, while every moving figure moves a wrist over 0.1 leg. The T is a mirror image, left to
// right, and has equal elbows; the forward point has its lead arm forward at shoulder height, the
// elbows far apart: the rendered symmetry is the one is_symmetric says.
TEST(synth, tuning_family_held_poses_hold_still_with_their_symmetry) {
  using Eigen::Vector3d;
  int held[2] = {0, 0}, point_leads[2] = {0, 0}, moving = 0;
  for (std::uint64_t seed = 1; seed <= 8; ++seed) {
    synth_options o = short_dance(seed);
    o.choreography.num_phrases = 4;
    o.choreography.family = move_family::wide;
    const auto d = synthesize_dance(o);
    ASSERT_TRUE(d) << d.error().describe();
    const motion& m = d->dance;
    const auto p = forward_kinematics(m);
    ASSERT_TRUE(p);
    const double leg = measure_body(m, find_body_roles(m)).leg_length;
    ASSERT_GT(leg, 0.0);
    const skeleton& s = m.skeleton;
    const auto point = [&](const char* name) {
      const int i = s.find(name);
      EXPECT_GE(i, 0) << name;
      return static_cast<std::size_t>(std::max(i, 0));
    };
    // Side 0 is the dancer's left (choreography.h's lead_side), side 1 her right.
    const std::size_t collar[2] = {point("LeftCollar"), point("RightCollar")};
    const std::size_t shoulder[2] = {point("LeftShoulder"), point("RightShoulder")};
    const std::size_t elbow[2] = {point("LeftElbow"), point("RightElbow")};
    const std::size_t wrist[2] = {point("LeftWrist"), point("RightWrist")};
    // The wrist from its shoulder, in the chest's frame: x the body's left, y up, z forward.
    const auto arm = [&](std::size_t f, int side) -> Vector3d {
      const auto i = static_cast<std::size_t>(side);
      return p->rotation(f, collar[i]).conjugate() * (p->position(f, wrist[i]) - p->position(f, shoulder[i]));
    };
    const double beat = 60.0 / o.bpm;
    for (const synth_unit& u : d->plan.units) {
      const bool is_held = u.arms == arm_pattern::arms_out_hold || u.arms == arm_pattern::forward_point_hold;
      const std::string what = std::string(arm_pattern_name(u.arms)) + " seed " + std::to_string(seed) +
                               " from count " + std::to_string(u.first_count);
      const auto first =
          static_cast<std::size_t>(frame_at(o.start_s + (u.first_count + 0.25) * beat, m.frame_time_s));
      const auto last = static_cast<std::size_t>(
          frame_at(o.start_s + (u.first_count + u.num_counts - 0.25) * beat, m.frame_time_s));
      double moved = 0.0, mirror = 0.0, elbows = 1e9, elbows_max = 0.0;
      for (std::size_t f = first; f <= last; ++f) {
        for (int side = 0; side < 2; ++side)
          moved = std::max(moved, (arm(f, side) - arm(first, side)).norm() / leg);
        const Vector3d l = arm(f, 0), r = arm(f, 1);
        mirror = std::max(mirror, (l - Vector3d(-r.x(), r.y(), r.z())).norm() / leg);
        const double de = std::fabs(elbow_angle_deg(*p, f, static_cast<int>(shoulder[0]),
                                                    static_cast<int>(elbow[0]), static_cast<int>(wrist[0])) -
                                    elbow_angle_deg(*p, f, static_cast<int>(shoulder[1]),
                                                    static_cast<int>(elbow[1]), static_cast<int>(wrist[1])));
        elbows = std::min(elbows, de);
        elbows_max = std::max(elbows_max, de);
      }
      if (!is_held) {
        EXPECT_GT(moved, 0.1) << "a moving figure held still: " << what;
        ++moving;
        continue;
      }
      EXPECT_LT(moved, 0.01) << "leg lengths, " << what;
      const bool looks_symmetric = mirror < 0.01 && elbows_max < 0.5;
      EXPECT_EQ(looks_symmetric, is_symmetric(u.arms))
          << what << ": mirror " << mirror << " leg, elbows " << elbows << "-" << elbows_max << " deg";
      const Vector3d l = arm(first, 0), r = arm(first, 1);
      if (u.arms == arm_pattern::arms_out_hold) {
        ++held[0];
        // Straight out to the sides at shoulder height.
        EXPECT_GT(l.x(), 0.5 * l.norm()) << what;
        EXPECT_LT(r.x(), -0.5 * r.norm()) << what;
        for (const Vector3d& a : {l, r}) EXPECT_LT(std::fabs(a.y()), 0.1 * leg) << what;
      } else {
        ++held[1];
        ++point_leads[u.lead_side];
        EXPECT_GT(elbows, 50.0) << what;
        const Vector3d& lead = u.lead_side == 0 ? l : r;
        const Vector3d& other = u.lead_side == 0 ? r : l;
        // The lead arm points forward at shoulder height; the other hand is on the hip, below it.
        EXPECT_GT(lead.z(), 0.9 * lead.norm()) << what;
        EXPECT_LT(std::fabs(lead.y()), 0.1 * leg) << what;
        EXPECT_LT(other.y(), -0.2 * leg) << what;
      }
    }
  }
  EXPECT_GE(held[0], 3) << "too few arms_out_hold units to test";
  EXPECT_GE(held[1], 3) << "too few forward_point_hold units to test";
  EXPECT_GE(point_leads[0], 1) << "no forward point led by the left arm";
  EXPECT_GE(point_leads[1], 1) << "no forward point led by the right arm";
  EXPECT_GE(moving, 10);
}

TEST(synth, tempo_and_frame_rate_range) {
  // The tempo engineer's range: 70-180 BPM at 30/40/60/120 fps.
  for (double bpm : {70.0, 180.0}) {
    for (double fps : {30.0, 40.0, 60.0, 120.0}) {
      synth_options o = short_dance(5);
      o.bpm = bpm;
      o.fps = fps;
      o.choreography.num_phrases = 1;
      const auto d = synthesize_dance(o);
      ASSERT_TRUE(d) << bpm << " " << fps;
      const double end = o.start_s + 8.5 * 60.0 / bpm;
      EXPECT_NEAR(d->dance.duration_s(), end, 1.0 / fps + 1e-9);
      for (double v : d->dance.values) ASSERT_TRUE(std::isfinite(v));
    }
  }
}

TEST(synth, noise_changes_motion_not_truth) {
  synth_options o = short_dance(4);
  const auto clean = synthesize_dance(o);
  o.jitter_deg = 1.0;
  o.wobble_beats = 0.1;
  o.behind_beat_s = 0.05;
  const auto noisy = synthesize_dance(o);
  ASSERT_TRUE(clean && noisy);
  EXPECT_EQ(clean->boundary_counts, noisy->boundary_counts);
  EXPECT_NE(clean->dance.values, noisy->dance.values);
  // The dancer lands late: by 0.05 s plus a wobble of at most 0.1 beat.
  ASSERT_EQ(clean->landing_times_s[0].size(), noisy->landing_times_s[0].size());
  for (std::size_t i = 0; i < clean->landing_times_s[0].size(); ++i) {
    const double late = noisy->landing_times_s[0][i] - clean->landing_times_s[0][i];
    EXPECT_GE(late, 0.05 - 0.05 - 1e-9);
    EXPECT_LE(late, 0.05 + 0.05 + 1e-9);
  }
}

}  // namespace
}  // namespace dancecut
