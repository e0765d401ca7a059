// Headers and channels that lie: frame rates that do not fit the motion, position channels that
// repeat the OFFSET or hold world coordinates, rotation-only roots, leaf joints without End Site.
#include "dancecut/skeleton/motion_check.h"

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <string>

#include "dancecut/bvh/reader.h"
#include "dancecut/skeleton/forward_kinematics.h"
#include "dancecut/synth/dancer.h"
#include "test_support.h"

namespace dancecut {
namespace {

// A stick figure in cm (height 170) whose root moves along X at `speed_cm_per_frame`, its feet
// with it, at `fps` declared; with a bounce, the root also moves up and down by `bounce_cm`,
// `bounce_per_frame` cycles per frame.
std::string walking_figure(double speed_cm_per_frame, double fps, int frames, double bounce_cm = 0.0,
                           double bounce_per_frame = 0.0) {
  std::ostringstream b;
  b << "HIERARCHY\nROOT Hips\n{\n OFFSET 0 0 0\n CHANNELS 6 Xposition Yposition Zposition Zrotation "
       "Xrotation Yrotation\n";
  for (const char* side : {"Left", "Right"}) {
    const double x = side[0] == 'L' ? 9 : -9;
    b << " JOINT " << side << "UpLeg\n {\n  OFFSET " << x
      << " -5 0\n  CHANNELS 3 Zrotation Xrotation Yrotation\n"
      << "  JOINT " << side << "Leg\n  {\n   OFFSET 0 -42 0\n   CHANNELS 3 Zrotation Xrotation Yrotation\n"
      << "   JOINT " << side
      << "Foot\n   {\n    OFFSET 0 -41 0\n    CHANNELS 3 Zrotation Xrotation Yrotation\n"
      << "    JOINT " << side
      << "ToeBase\n    {\n     OFFSET 0 -5 12\n     CHANNELS 3 Zrotation Xrotation Yrotation\n"
      << "     End Site\n     {\n      OFFSET 0 0 5\n     }\n    }\n   }\n  }\n }\n";
  }
  b << " JOINT Spine\n {\n  OFFSET 0 20 0\n  CHANNELS 3 Zrotation Xrotation Yrotation\n"
    << "  JOINT Neck\n  {\n   OFFSET 0 30 0\n   CHANNELS 3 Zrotation Xrotation Yrotation\n"
    << "   JOINT Head\n   {\n    OFFSET 0 10 0\n    CHANNELS 3 Zrotation Xrotation Yrotation\n"
    << "    End Site\n    {\n     OFFSET 0 17 0\n    }\n   }\n  }\n";
  for (const char* side : {"Left", "Right"}) {
    const double x = side[0] == 'L' ? 1 : -1;
    b << "  JOINT " << side << "Arm\n  {\n   OFFSET " << 17 * x
      << " 25 0\n   CHANNELS 3 Zrotation Xrotation Yrotation\n"
      << "   JOINT " << side << "ForeArm\n   {\n    OFFSET " << 28 * x
      << " 0 0\n    CHANNELS 3 Zrotation Xrotation Yrotation\n"
      << "    JOINT " << side << "Hand\n    {\n     OFFSET " << 25 * x
      << " 0 0\n     CHANNELS 3 Zrotation Xrotation Yrotation\n"
      << "     End Site\n     {\n      OFFSET " << 8 * x << " 0 0\n     }\n    }\n   }\n  }\n";
  }
  b << " }\n}\nMOTION\nFrames: " << frames << "\nFrame Time: " << 1.0 / fps << "\n";
  const int channels = 6 + 2 * 4 * 3 + 3 * 3 + 2 * 3 * 3;
  for (int f = 0; f < frames; ++f) {
    b << f * speed_cm_per_frame << " " << 93.0 + bounce_cm * std::sin(2.0 * M_PI * bounce_per_frame * f)
      << " 0";
    for (int c = 3; c < channels; ++c) b << " 0";
    b << "\n";
  }
  return b.str();
}

frame_rate_check check(const motion& m) {
  const body_roles roles = find_body_roles(m);
  return check_frame_rate(m, roles, measure_body(m, roles));
}

TEST(frame_rate, feet_faster_than_a_dancer_are_suspicious) {
  // 1.4 m/s (a walk, 0.82 body heights/s) at 60 fps: fine.
  auto slow = parse_bvh(walking_figure(140.0 / 60.0, 60.0, 200));
  ASSERT_TRUE(slow) << slow.error().describe();
  const frame_rate_check a = check(*slow);
  ASSERT_TRUE(a.measured);
  EXPECT_NEAR(a.foot_p95_bh_per_s, 140.0 / 170.0, 0.01);
  EXPECT_NEAR(a.hips_p95_bh_per_s, 140.0 / 170.0, 0.01);
  EXPECT_FALSE(a.suspicious) << a.message;
  EXPECT_TRUE(a.message.empty());
  // The same frames declared at 240 fps: 5.6 m/s, 3.3 body heights/s, sustained: fast, but the
  // shared takes' feet reach 4.07 at their true rates (a cartwheel), so not suspicious.
  auto quick = parse_bvh(walking_figure(140.0 / 60.0, 240.0, 200));
  ASSERT_TRUE(quick);
  const frame_rate_check q = check(*quick);
  EXPECT_NEAR(q.foot_p95_bh_per_s, 4.0 * 140.0 / 170.0, 0.02);
  EXPECT_FALSE(q.suspicious) << q.message;
  // Declared at 360 fps: 8.4 m/s, 4.9 body heights/s, sustained: over the 4.5 limit.
  auto fast = parse_bvh(walking_figure(140.0 / 60.0, 360.0, 300));
  ASSERT_TRUE(fast);
  const frame_rate_check b = check(*fast);
  EXPECT_TRUE(b.suspicious);
  EXPECT_NEAR(b.foot_p95_bh_per_s, 6.0 * 140.0 / 170.0, 0.03);
  EXPECT_NE(b.message.find("--fps"), std::string::npos) << b.message;
  EXPECT_GT(b.likely_fps, 0.0);
  EXPECT_LT(b.likely_fps, 360.0);
  // --fps puts it right.
  motion fixed = *fast;
  ASSERT_TRUE(override_frame_rate(fixed, 60.0));
  EXPECT_NEAR(fixed.frame_time_s, 1.0 / 60.0, 1e-15);
  EXPECT_FALSE(check(fixed).suspicious);
  EXPECT_FALSE(override_frame_rate(fixed, 0.0));
  EXPECT_FALSE(override_frame_rate(fixed, std::nan("")));
  EXPECT_FALSE(override_frame_rate(fixed, -30.0));
}

TEST(frame_rate, a_centre_falling_faster_than_gravity_is_suspicious) {
  // A walk at 1.2 m/s (0.71 body heights/s) that bounces 4 cm at 2 Hz, captured at 60 fps: the
  // centre's downward acceleration peaks at 0.04 (4 pi)^2 = 6.3 m/s^2 = 0.64 g (0.62 through the
  // 50 ms second difference): a dancer's bounce.
  const double per_frame = 2.0 / 60.0;
  auto real = parse_bvh(walking_figure(120.0 / 60.0, 60.0, 240, 4.0, per_frame));
  ASSERT_TRUE(real) << real.error().describe();
  const frame_rate_check a = check(*real);
  ASSERT_TRUE(a.measured);
  EXPECT_NEAR(a.centre_fall_p99_g, 0.62, 0.04);
  EXPECT_FALSE(a.suspicious) << a.message;
  // The same frames declared at 120 fps: the feet (1.4 BH/s) stay well under their own limit,
  // but the centre now falls at 4 x 0.64 g (2.2 through the window): faster than gravity.
  auto doubled = parse_bvh(walking_figure(120.0 / 60.0, 120.0, 240, 4.0, per_frame));
  ASSERT_TRUE(doubled);
  const frame_rate_check b = check(*doubled);
  EXPECT_LT(b.foot_p95_bh_per_s, 0.5 * b.limit_bh_per_s);
  EXPECT_NEAR(b.centre_fall_p99_g, 2.2, 0.1);
  EXPECT_TRUE(b.suspicious);
  EXPECT_NE(b.message.find("centre falls"), std::string::npos) << b.message;
  EXPECT_EQ(b.message.find("feet move"), std::string::npos) << b.message;
  EXPECT_DOUBLE_EQ(b.likely_fps, 60.0) << b.message;
}

TEST(frame_rate, a_doubled_take_whose_feet_still_walk_is_caught_by_its_fall) {
  // Perfume's A_test at twice its rate: its feet read 1.00 body heights per second (a brisk walk),
  // its centre falls at 3.8 g. Here a slow walk (0.5 m/s) bouncing 6 cm at 2 Hz at 60 fps: the
  // centre falls at 0.06 (4 pi)^2 = 0.97 g (0.93 through the 50 ms second difference), a dancer's
  // bounce, the feet at 0.5 BH/s; declared at 120 fps the feet read 1.0 BH/s, as A_test's, and
  // the fall 3.4 g (the window spans more of the bounce): caught by the fall alone.
  const double per_frame = 2.0 / 60.0;
  auto real = parse_bvh(walking_figure(50.0 / 60.0, 60.0, 240, 6.0, per_frame));
  ASSERT_TRUE(real) << real.error().describe();
  const frame_rate_check a = check(*real);
  EXPECT_NEAR(a.centre_fall_p99_g, 0.93, 0.05);
  EXPECT_FALSE(a.suspicious) << a.message;
  auto doubled = parse_bvh(walking_figure(50.0 / 60.0, 120.0, 240, 6.0, per_frame));
  ASSERT_TRUE(doubled);
  const frame_rate_check b = check(*doubled);
  EXPECT_NEAR(b.foot_p95_bh_per_s, 2.0 * a.foot_p95_bh_per_s, 0.05);
  EXPECT_LT(b.foot_p95_bh_per_s, 1.1);
  EXPECT_GT(b.centre_fall_p99_g, 1.5 * b.fall_limit_g);
  EXPECT_TRUE(b.suspicious);
  EXPECT_NE(b.message.find("centre falls"), std::string::npos) << b.message;
  EXPECT_EQ(b.message.find("feet move"), std::string::npos) << b.message;
  EXPECT_DOUBLE_EQ(b.likely_fps, 60.0) << b.message;
  // The real A_test, when the shared data is here.
  DANCECUT_REQUIRE_SHARED(path, "perfume/A_test.bvh");
  auto m = read_bvh_file(path);
  ASSERT_TRUE(m);
  motion wrong = *m;
  ASSERT_TRUE(override_frame_rate(wrong, 2.0 * m->fps()));
  const frame_rate_check w = check(wrong);
  EXPECT_LT(w.foot_p95_bh_per_s, 1.2) << "its doubled feet walk";
  EXPECT_GT(w.centre_fall_p99_g, 1.5 * w.fall_limit_g);
  EXPECT_TRUE(w.suspicious);
  EXPECT_EQ(w.message.find("feet move"), std::string::npos) << w.message;
  EXPECT_DOUBLE_EQ(w.likely_fps, m->fps()) << w.message;
}

TEST(frame_rate, the_synthetic_dancer_is_not_called_wrong_at_its_rate) {
  // Its jumps are ballistic (in the air the body falls at standard gravity), so its centre falls at
  // about 1 g in the air and less elsewhere: every family, slow and fast, reads under the limit.
  // At twice its rate a dance with jumps falls at about 4 g and is caught, whatever its feet do.
  for (const move_family family : {move_family::classic, move_family::wide, move_family::wide_b}) {
    for (const double bpm : {100.0, 135.0, 170.0}) {
      for (const std::uint64_t seed : {3u, 4u}) {
        synth_options so;
        so.bpm = bpm;
        so.choreography.family = family;
        so.choreography.num_phrases = 4;
        so.choreography.seed = seed + static_cast<std::uint64_t>(bpm);
        result<synth_dance> d = synthesize_dance(so);
        ASSERT_TRUE(d) << d.error().message;
        const std::string what = std::string(move_family_name(family)) + " " + std::to_string(bpm) +
                                 " BPM seed " + std::to_string(so.choreography.seed);
        const frame_rate_check c = check(d->dance);
        EXPECT_FALSE(c.suspicious) << what << ": " << c.message;
        EXPECT_LT(c.centre_fall_p99_g, 1.3) << what;
        // Jumps land on every other count of a jump unit: with three or more, the dancer is in the
        // air over 3 % of the dance (half a count, at most 0.25 s, each), more than the 1 % the
        // 99th percentile leaves out.
        int jumps = 0;
        for (const synth_unit& u : d->plan.units)
          if (u.feet == foot_rhythm::jumps) jumps += (u.num_counts + 1) / 2;
        if (jumps < 3) continue;
        EXPECT_GT(c.centre_fall_p99_g, 0.9) << what << ": in the air the centre falls at 1 g";
        motion wrong = d->dance;
        ASSERT_TRUE(override_frame_rate(wrong, 2.0 * d->dance.fps()));
        const frame_rate_check w = check(wrong);
        EXPECT_TRUE(w.suspicious) << what << " at twice its rate: fall " << w.centre_fall_p99_g;
      }
    }
  }
}

TEST(frame_rate, not_measured_without_feet) {
  auto r = parse_bvh(
      "HIERARCHY\nROOT A\n{\n OFFSET 0 0 0\n CHANNELS 3 Xposition Yposition Zposition\n End Site\n {\n  "
      "OFFSET 0 7 0\n }\n}\n"
      "MOTION\nFrames: 3\nFrame Time: 0.01\n0 0 0\n100 0 0\n200 0 0\n");
  ASSERT_TRUE(r);
  const frame_rate_check c = check(*r);
  EXPECT_FALSE(c.measured);
  EXPECT_FALSE(c.suspicious);
}

TEST(frame_rate, shared_takes_at_their_header_rates_are_fine) {
  // Every shared take, its feet's statistic at the header's rate and at twice and three times it
  // (docs/conventions.md, "Frame rate"): none warns at its true rate; most warn at 2x and 3x
  // (the feet too fast, or the centre falling faster than gravity); the calmest takes do not (the
  // check flags motion no dancer makes, not every wrong header).
  struct take {
    const char* rel;
    bool warns_at_2x, warns_at_3x;
  };
  const take takes[] = {{"perfume/A_test.bvh", true, true},
                        {"perfume/B_test.bvh", true, true},
                        {"perfume/C_test.bvh", false, false},
                        {"perfume/aachan.bvh", true, true},
                        {"perfume/kashiyuka.bvh", true, true},
                        {"perfume/nocchi.bvh", true, true},
                        {"bandai_namco/dataset-1_dance-short_normal_001.bvh", true, true},
                        {"cmu_dance/05_02.bvh", false, true},
                        {"cmu_dance/05_06.bvh", true, true},
                        {"cmu_dance/05_12.bvh", false, false},
                        {"cmu_dance/05_18.bvh", true, true}};
  for (const take& t : takes) {
    DANCECUT_REQUIRE_SHARED(path, t.rel);
    auto m = read_bvh_file(path);
    ASSERT_TRUE(m);
    const frame_rate_check c = check(*m);
    ASSERT_TRUE(c.measured) << t.rel;
    EXPECT_FALSE(c.suspicious) << t.rel << ": " << c.message;
    for (const double factor : {2.0, 3.0}) {
      motion wrong = *m;
      ASSERT_TRUE(override_frame_rate(wrong, factor * m->fps()));
      const frame_rate_check w = check(wrong);
      // The measure scales with the declared rate (within 15 %: the 50 ms window spans more of the motion at
      // a higher declared rate, smoothing it).
      EXPECT_NEAR(w.foot_p95_bh_per_s / c.foot_p95_bh_per_s, factor, 0.15 * factor)
          << t.rel << ": feet " << w.foot_p95_bh_per_s;
      // Accelerations scale with its square (0.55-1.15 of it: the window smooths more at 3x).
      const double fall = w.centre_fall_p99_g / c.centre_fall_p99_g;
      EXPECT_GT(fall, 0.55 * factor * factor)
          << t.rel << " at " << factor << "x: fall " << w.centre_fall_p99_g;
      EXPECT_LT(fall, 1.15 * factor * factor)
          << t.rel << " at " << factor << "x: fall " << w.centre_fall_p99_g;
      EXPECT_EQ(w.suspicious, factor == 2.0 ? t.warns_at_2x : t.warns_at_3x)
          << t.rel << " at " << factor << "x: feet " << w.foot_p95_bh_per_s << ", fall "
          << w.centre_fall_p99_g;
    }
  }
}

// Every non-root joint carries 6 channels; its position channels repeat the OFFSET (Bandai
// Namco, UCY) or hold the joint's world position.
std::string six_channel_chain(bool world) {
  std::ostringstream b;
  b << "HIERARCHY\nROOT Root\n{\n OFFSET 0 0 0\n CHANNELS 6 Xposition Yposition Zposition Zrotation "
       "Xrotation Yrotation\n"
    << " JOINT Mid\n {\n  OFFSET 0 -40 0\n  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation "
       "Yrotation\n"
    << "  JOINT Tip\n  {\n   OFFSET 0 -45 0\n   CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation "
       "Yrotation\n"
    << "   End Site\n   {\n    OFFSET 0 -5 0\n   }\n  }\n }\n}\nMOTION\nFrames: 10\nFrame Time: 0.02\n";
  for (int f = 0; f < 10; ++f) {
    const double x = 10.0 * f;
    b << x << " 90 0 0 0 0 ";
    if (world)
      b << x << " 50 0 0 0 0 " << x << " 5 0 0 0 0\n";
    else
      b << "0 -40 0 0 0 0 0 -45 0 0 0 0\n";
  }
  return b.str();
}

TEST(position_channels, repeating_the_offset_keeps_rest_lengths) {
  auto m = parse_bvh(six_channel_chain(false));
  ASSERT_TRUE(m) << m.error().describe();
  const channel_report r = inspect_channels(*m, 95.0);
  ASSERT_EQ(r.position_joints.size(), 2u);
  EXPECT_EQ(r.offset_copies, 2u);
  EXPECT_EQ(r.world, 0u);
  for (const auto& j : r.position_joints) EXPECT_EQ(j.kind, position_channels::offset_copy);
  ASSERT_FALSE(r.assumptions.empty());
  EXPECT_NE(r.assumptions[0].find("repeat their OFFSET"), std::string::npos) << r.assumptions[0];
  auto p = forward_kinematics(*m);
  ASSERT_TRUE(p);
  EXPECT_NEAR((p->position(5, 2) - p->position(5, 1)).norm(), 45.0, 1e-9);
  EXPECT_NEAR((p->position(5, 1) - p->position(5, 0)).norm(), 40.0, 1e-9);
}

TEST(position_channels, world_coordinates_are_ignored) {
  auto m = parse_bvh(six_channel_chain(true));
  ASSERT_TRUE(m) << m.error().describe();
  const channel_report r = inspect_channels(*m, 95.0);
  EXPECT_EQ(r.world, 2u);
  EXPECT_EQ(r.offset_copies, 0u);
  // Read as they are, the bones would be 90+ cm long (parent + world position).
  auto before = forward_kinematics(*m);
  ASSERT_TRUE(before);
  EXPECT_GT((before->position(5, 1) - before->position(5, 0)).norm(), 45.0);
  motion fixed = *m;
  EXPECT_EQ(pin_world_position_channels(fixed, r), 2u);
  auto after = forward_kinematics(fixed);
  ASSERT_TRUE(after);
  for (std::size_t f = 0; f < 10; ++f) {
    EXPECT_NEAR((after->position(f, 1) - after->position(f, 0)).norm(), 40.0, 1e-9);
    EXPECT_NEAR((after->position(f, 2) - after->position(f, 1)).norm(), 45.0, 1e-9);
    EXPECT_NEAR(after->position(f, 2).x(), 10.0 * static_cast<double>(f),
                1e-9);  // the joints follow the root
  }
}

TEST(position_channels, moving_translation_under_a_static_root_is_kept) {
  // Bandai Namco's Hips carry the body's travel below a joint_Root that stays put.
  DANCECUT_REQUIRE_SHARED(path, "bandai_namco/dataset-1_dance-short_normal_001.bvh");
  auto m = read_bvh_file(path);
  ASSERT_TRUE(m);
  const channel_report r = inspect_channels(*m, 140.0);
  EXPECT_EQ(r.world, 0u);
  EXPECT_EQ(r.animated, 1u);
  EXPECT_EQ(r.offset_copies + r.animated, r.position_joints.size());
  EXPECT_EQ(m->skeleton.names[static_cast<std::size_t>(r.position_joints[0].point)], "Hips");
}

TEST(channels, rotation_only_root_and_leaf_joints) {
  // three.js' pirouette.bvh style: a root with 3 rotation channels; a leaf joint with channels
  // and no End Site.
  auto m = parse_bvh(
      "HIERARCHY\nROOT hip\n{\n OFFSET 0 0 0\n CHANNELS 3 Zrotation Xrotation Yrotation\n JOINT chest\n {\n"
      "  OFFSET 0 30 0\n  CHANNELS 3 Zrotation Xrotation Yrotation\n  JOINT head\n  {\n   OFFSET 0 30 0\n"
      "   CHANNELS 3 Zrotation Xrotation Yrotation\n  }\n }\n}\nMOTION\nFrames: 2\nFrame Time: 0.04\n"
      "0 0 0 0 0 0 0 0 0\r\n10 0 0 0 0 0 0 0 0\r\n");
  ASSERT_TRUE(m) << m.error().describe();
  const channel_report r = inspect_channels(*m, 60.0);
  EXPECT_TRUE(r.rotation_only_root);
  EXPECT_EQ(r.leaf_joints, 1u);
  bool said_root = false, said_leaf = false;
  for (const auto& a : r.assumptions) {
    said_root = said_root || a.find("rotation channels only") != std::string::npos;
    said_leaf = said_leaf || a.find("no End Site") != std::string::npos;
  }
  EXPECT_TRUE(said_root);
  EXPECT_TRUE(said_leaf);
  EXPECT_EQ(position_channels_name(position_channels::world), "world");
}

}  // namespace
}  // namespace dancecut
