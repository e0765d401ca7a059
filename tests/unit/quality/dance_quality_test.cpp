// Tests of the dance quality scores (include/dancecut/quality/dance_quality.h).
#include "dancecut/quality/dance_quality.h"

#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "dancecut/bvh/reader.h"
#include "dancecut/features/feature_set.h"
#include "dancecut/features/foot_contact.h"
#include "dancecut/synth/dancer.h"
#include "test_support.h"

namespace dancecut {
namespace {

synth_dance make_dance(std::uint64_t seed, double bpm = 120.0) {
  synth_options o;
  o.bpm = bpm;
  o.fps = 60.0;
  o.choreography.seed = seed;
  o.choreography.num_phrases = 2;
  result<synth_dance> d = synthesize_dance(o);
  if (!d) throw std::runtime_error(d.error().describe());
  return std::move(*d);
}

std::vector<double> shifted(const std::vector<double>& v, double by) {
  std::vector<double> out;
  for (double t : v) out.push_back(t + by);
  return out;
}

// The scores read every joint but the End Sites, in the skeleton's order.
TEST(scored_joints, every_joint_but_the_end_sites) {
  const synth_dance d = make_dance(3);
  const skeleton& sk = d.dance.skeleton;
  const std::vector<std::size_t> j = scored_joints(sk);
  std::size_t end_sites = 0;
  for (std::size_t q = 0; q < sk.num_points(); ++q) end_sites += sk.end_site[q] ? 1 : 0;
  ASSERT_GT(end_sites, 0u);
  EXPECT_EQ(j.size() + end_sites, sk.num_points());
  for (std::size_t k = 0; k < j.size(); ++k) {
    EXPECT_FALSE(sk.end_site[j[k]]);
    if (k > 0) {
      EXPECT_LT(j[k - 1], j[k]);
    }
  }
}

// The toe slide's kernel: the horizontal speed by central differences (one-sided at the ends),
// the up axis left out, in units of `unit` per second.
TEST(floor_speeds, central_differences_on_the_floor_only) {
  poses p;
  p.num_frames = 4;
  p.num_points = 2;
  // Point 1 moves 0, 1, 3, 6 cm along x (and up and down along y, the up axis); point 0 is still.
  const double x[] = {0.0, 1.0, 3.0, 6.0}, y[] = {0.0, 5.0, -2.0, 7.0};
  for (std::size_t f = 0; f < 4; ++f) {
    p.positions.push_back(Eigen::Vector3d::Zero());
    p.positions.push_back(Eigen::Vector3d(x[f], y[f], 0.0));
  }
  const double rate = 60.0, leg = 2.0;
  const std::vector<double> v = floor_speeds(p, 1, 1, rate, leg);
  ASSERT_EQ(v.size(), 4u);
  EXPECT_NEAR(v[0], 1.0 * rate / leg, 1e-12);        // forward difference at the first frame
  EXPECT_NEAR(v[1], 3.0 / 2.0 * rate / leg, 1e-12);  // (3 - 0) / 2 frames
  EXPECT_NEAR(v[2], 5.0 / 2.0 * rate / leg, 1e-12);
  EXPECT_NEAR(v[3], 3.0 * rate / leg, 1e-12);  // backward difference at the last
  for (double s : floor_speeds(p, 0, 1, rate, leg)) EXPECT_EQ(s, 0.0);
  // With z up, the y motion counts too.
  EXPECT_NEAR(floor_speeds(p, 1, 2, rate, leg)[1], std::hypot(3.0, -2.0) / 2.0 * rate / leg, 1e-12);
  p.num_frames = 1;
  p.positions.resize(2);
  EXPECT_EQ(floor_speeds(p, 1, 1, rate, leg), std::vector<double>(1, 0.0));
}

TEST(beat_align_score, hand_computed) {
  const double kin[] = {0.0, 1.05};
  const double music[] = {0.0, 1.0, 2.0};
  // 0.0 sits on a beat (1); 1.05 is 0.05 s = one sigma from 1.0 (exp(-1/2)).
  EXPECT_NEAR(beat_align_score(kin, music, 0.05), (1.0 + std::exp(-0.5)) / 2.0, 1e-12);
  // Bailando's direction: 2.0 is 0.95 s from the nearest kinematic beat (~0).
  EXPECT_NEAR(beat_align_score(music, kin, 0.05), (1.0 + std::exp(-0.5) + std::exp(-0.95 * 0.95 / 0.005)) / 3.0, 1e-12);
  EXPECT_EQ(beat_align_score({}, music, 0.05), 0.0);
}

// A body that holds one pose and travels along X with speed A (1 - cos(2 pi t / T)): its speed
// stops exactly on the beats t = k T, so its kinematic beats are the music's.
TEST(score_dance, kinematic_beats_on_the_beat_score_high_and_off_beat_low) {
  const synth_dance d = make_dance(3);
  motion pulse = d.dance;
  const std::size_t nc = pulse.skeleton.num_channels();
  const double beat = 0.5, w = 2.0 * 3.14159265358979323846 / beat;
  for (std::size_t f = 0; f < pulse.num_frames; ++f) {
    const double t = static_cast<double>(f) * pulse.frame_time_s;
    for (std::size_t c = 0; c < nc; ++c) pulse.values[f * nc + c] = d.dance.values[(pulse.num_frames / 2) * nc + c];
    pulse.values[f * nc + 0] += 40.0 * (t - std::sin(w * t) / w);
  }
  std::vector<double> beats;
  for (double t = 0.0; t < pulse.duration_s(); t += beat) beats.push_back(t);
  result<dance_quality> on = score_dance(pulse, beats);
  result<dance_quality> off = score_dance(pulse, shifted(beats, beat / 2.0));
  ASSERT_TRUE(on && off);
  EXPECT_GE(on->kinematic_beats_s.size(), beats.size() - 3);
  EXPECT_GT(on->beat_align_score, 0.95);
  EXPECT_LT(off->beat_align_score, 0.05);
  EXPECT_EQ(on->joins, 0u);
  EXPECT_EQ(on->seam_jerk_ratio, 0.0);
}

// The Perfume dance scored on its own counts (130 BPM from 2.8 s) against the same grid half a
// beat late: real dancers stop on the beat.
TEST(score_dance, perfume_on_its_counts_beats_half_a_beat_off) {
  DANCECUT_REQUIRE_SHARED(path, "perfume/aachan.bvh");
  result<motion> m = read_bvh_file(path);
  ASSERT_TRUE(m);
  std::vector<double> counts;
  for (double t = 2.8; t < m->duration_s(); t += 60.0 / 130.0) counts.push_back(t);
  result<dance_quality> on = score_dance(*m, counts);
  result<dance_quality> off = score_dance(*m, shifted(counts, 30.0 / 130.0));
  ASSERT_TRUE(on && off);
  EXPECT_GT(on->beat_align_score, off->beat_align_score + 0.1);
}

TEST(score_dance, sliding_feet_under_an_accelerating_root_score_worse) {
  const synth_dance d = make_dance(5);
  motion sliding = d.dance;
  // Drag the whole body along X with a growing speed: the feet slide with the root.
  const std::size_t nc = sliding.skeleton.num_channels();
  for (std::size_t f = 0; f < sliding.num_frames; ++f) {
    const double t = static_cast<double>(f) * sliding.frame_time_s;
    sliding.values[f * nc + 0] += 20.0 * t * t * (1.0 + 0.5 * std::sin(3.0 * t));
  }
  result<dance_quality> still = score_dance(d.dance, d.count_times_s);
  result<dance_quality> slid = score_dance(sliding, d.count_times_s);
  ASSERT_TRUE(still && slid);
  EXPECT_GT(slid->physical_foot_contact, 5.0 * still->physical_foot_contact);
  EXPECT_GT(slid->toe_slide_leg_per_s, 5.0 * still->toe_slide_leg_per_s);
}

TEST(score_dance, hard_cuts_show_in_the_seam_ratio_and_their_absence_does_not) {
  const synth_dance a = make_dance(7), b = make_dance(8);
  // Splice b's second half onto a's first half at the same frame: a hard cut between poses.
  motion spliced = a.dance;
  const std::size_t nc = spliced.skeleton.num_channels();
  const std::size_t cut = spliced.num_frames / 2;
  for (std::size_t f = cut; f < std::min(spliced.num_frames, b.dance.num_frames); ++f)
    for (std::size_t c = 0; c < nc; ++c) spliced.values[f * nc + c] = b.dance.values[f * nc + c];
  const double cut_s[] = {static_cast<double>(cut) * spliced.frame_time_s};
  result<dance_quality> hard = score_dance(spliced, a.count_times_s, cut_s);
  result<dance_quality> none = score_dance(a.dance, a.count_times_s, cut_s);
  ASSERT_TRUE(hard && none);
  EXPECT_GT(hard->seam_jerk_ratio, 3.0);
  EXPECT_LT(none->seam_jerk_ratio, 2.0);
}

// The seam ratio compares the joins with the inside of the units: a still lead-in before the
// first beat is no unit, so holding the first pose for 4 s more changes the ratio by under 1 %.
TEST(score_dance, a_still_lead_in_is_not_inside_the_units) {
  const synth_dance a = make_dance(7);
  const std::size_t nc = a.dance.skeleton.num_channels();
  const auto extra = static_cast<std::size_t>(std::llround(4.0 / a.dance.frame_time_s));
  motion longer = a.dance;
  longer.num_frames += extra;
  longer.values.assign(a.dance.values.begin(), a.dance.values.begin() + static_cast<std::ptrdiff_t>(nc));
  for (std::size_t f = 1; f < extra; ++f)
    longer.values.insert(longer.values.end(), a.dance.values.begin(),
                         a.dance.values.begin() + static_cast<std::ptrdiff_t>(nc));
  longer.values.insert(longer.values.end(), a.dance.values.begin(), a.dance.values.end());
  const double shift = static_cast<double>(extra) * a.dance.frame_time_s;
  const std::vector<double> joins{a.boundary_times_s[2], a.boundary_times_s[4]};
  quality_options o;
  o.join_window_s = 0.16;  // not a whole number of frames: no frame sits on the window's edge
  result<dance_quality> q = score_dance(a.dance, a.count_times_s, joins, o);
  result<dance_quality> ql = score_dance(longer, shifted(a.count_times_s, shift), shifted(joins, shift), o);
  ASSERT_TRUE(q && ql);
  ASSERT_GT(q->seam_jerk_ratio, 0.0);
  EXPECT_NEAR(ql->seam_jerk_ratio / q->seam_jerk_ratio, 1.0, 0.01);
}

TEST(score_dance, refuses_bad_input) {
  const synth_dance d = make_dance(1);
  quality_options o;
  o.beat_sigma_s = 0.0;
  result<dance_quality> r = score_dance(d.dance, d.count_times_s, {}, o);
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().message.find("beat_sigma_s"), std::string::npos);
  const double nan_beat[] = {std::nan("")};
  EXPECT_FALSE(score_dance(d.dance, nan_beat));
  motion tiny = d.dance;
  tiny.num_frames = 4;
  tiny.values.resize(4 * tiny.skeleton.num_channels());
  EXPECT_FALSE(score_dance(tiny, d.count_times_s));
}

// A step danced 1.6 times slower than its take, as the contact rules' signals see it: the toe's
// speed-up rate passes the take-off threshold (8 leg/s^2) for one frame while the toe is still
// under the landing speed, then stays under it (accelerations fall with the square of the
// slow-down) while the toe rises 0.16 leg and comes down. The paper's rule drops the tentative
// take-off and reads the whole step as planted; with takeoff_on_lift the toe takes off the frame
// after it was last slow and lands when it slows again on the floor.
TEST(takeoff_on_lift, a_slowed_step_the_paper_rule_reads_as_planted_takes_off) {
  //                        0    1    2    3    4    5    6    7    8    9   10   11   12   13
  const std::vector<double> speed{0.0, 0.1, 0.3, 0.45, 0.6, 0.8, 0.9, 0.9, 0.8, 0.6, 0.4, 0.1, 0.0, 0.0};
  const std::vector<double> accel{0.0, 4.0, 8.5, 5.0, 5.0, 4.0, 2.0, 0.0, -2.0, -5.0, -6.0, -5.0, -1.0, 0.0};
  const std::vector<double> height{0.0,  0.0,  0.01, 0.03, 0.07, 0.12, 0.16,
                                   0.16, 0.12, 0.06, 0.02, 0.0,  0.0,  0.0};
  contact_thresholds t;
  std::vector<std::uint8_t> paper(speed.size()), lift(speed.size());
  const contact_events ev_paper = detect_contacts(speed, accel, height, t, paper);
  EXPECT_TRUE(ev_paper.takeoffs.empty());
  for (auto v : paper) EXPECT_EQ(v, 1);  // 0.16 leg in the air, "planted"
  t.takeoff_on_lift = true;
  const contact_events ev = detect_contacts(speed, accel, height, t, lift);
  EXPECT_EQ(ev.takeoffs, (std::vector<std::size_t>{4}));  // the frame after the toe was last slow
  EXPECT_EQ(ev.landings, (std::vector<std::size_t>{10}));
  EXPECT_EQ(lift, (std::vector<std::uint8_t>{1, 1, 1, 1, 0, 0, 0, 0, 0, 0, 1, 1, 1, 1}));
}

// A toe lifted while still slow (under the landing speed all the way up) does not land on the
// next frame in the air: it lands once it has moved or is back under the lift height.
TEST(takeoff_on_lift, a_slow_lift_lands_only_back_on_the_floor) {
  const std::vector<double> speed{0.1, 0.2, 0.3, 0.3, 0.3, 0.3, 0.2, 0.1, 0.1};
  const std::vector<double> accel(speed.size(), 0.0);
  const std::vector<double> height{0.0, 0.03, 0.07, 0.10, 0.12, 0.08, 0.05, 0.01, 0.0};
  contact_thresholds t;
  t.takeoff_on_lift = true;
  std::vector<std::uint8_t> c(speed.size());
  const contact_events ev = detect_contacts(speed, accel, height, t, c);
  EXPECT_EQ(ev.takeoffs, (std::vector<std::size_t>{2}));
  EXPECT_EQ(ev.landings, (std::vector<std::size_t>{6}));
  EXPECT_EQ(c, (std::vector<std::uint8_t>{1, 1, 0, 0, 0, 0, 1, 1, 1}));
  // Off (the default): the paper's rules, the toe planted throughout.
  t.takeoff_on_lift = false;
  const contact_events off = detect_contacts(speed, accel, height, t, c);
  EXPECT_TRUE(off.takeoffs.empty());
  for (auto v : c) EXPECT_EQ(v, 1);
}

// A synthetic take played 1.6 times slower (its channels interpolated): with the paper's rules
// its slowed steps read as planted, the toe high in the air; the score's rules
// (scored_feature_options, takeoff_on_lift on by default) see no planted toe higher than 0.1 leg
// (the landing rule accepts up to 0.15) and a toe slide near the take's, and the take at its own speed
// scores the same under both (its take-offs pass the paper's acceleration rule).
// A slowed swing stops at its top (0.14 leg, under the landing rule's 0.15 cap): the paper's rule
// lands it there and keeps it planted through the way down; with takeoff_on_lift the landing is
// undone once the toe moves again before it came under the lift height, and the toe lands on the
// floor.
TEST(takeoff_on_lift, a_landing_at_the_top_of_a_slowed_swing_is_undone) {
  const std::vector<double> speed{0.8, 0.6, 0.4, 0.2, 0.3, 0.6, 0.8, 0.6, 0.3, 0.1};
  const std::vector<double> accel{0.0, -5.0, -5.0, 0.0, 4.0, 5.0, 0.0, -5.0, -6.0, -2.0};
  const std::vector<double> height{0.10, 0.12, 0.14, 0.14, 0.13, 0.11, 0.08, 0.05, 0.02, 0.0};
  contact_thresholds t;
  std::vector<std::uint8_t> c(speed.size());
  const contact_events paper = detect_contacts(speed, accel, height, t, c);
  EXPECT_EQ(paper.landings, (std::vector<std::size_t>{2}));
  EXPECT_EQ(c, (std::vector<std::uint8_t>{0, 0, 1, 1, 1, 1, 1, 1, 1, 1}));
  t.takeoff_on_lift = true;
  const contact_events ev = detect_contacts(speed, accel, height, t, c);
  EXPECT_EQ(ev.landings, (std::vector<std::size_t>{8}));
  EXPECT_TRUE(ev.takeoffs.empty());
  EXPECT_EQ(c, (std::vector<std::uint8_t>{0, 0, 0, 0, 0, 0, 0, 0, 1, 1}));
}

TEST(score_dance, a_slowed_take_keeps_its_steps_in_the_air_with_the_lift_rule) {
  const synth_dance d = make_dance(3);
  const double k = 1.6;
  const std::size_t nc = d.dance.skeleton.num_channels();
  motion slow = d.dance;
  slow.num_frames = static_cast<std::size_t>(std::floor(static_cast<double>(d.dance.num_frames - 1) * k)) + 1;
  slow.values.assign(slow.num_frames * nc, 0.0);
  for (std::size_t f = 0; f < slow.num_frames; ++f) {
    const double x = static_cast<double>(f) / k;
    const auto a = std::min(static_cast<std::size_t>(x), d.dance.num_frames - 1);
    const std::size_t b = std::min(a + 1, d.dance.num_frames - 1);
    const double w = x - static_cast<double>(a);
    for (std::size_t c = 0; c < nc; ++c)
      slow.values[f * nc + c] = (1.0 - w) * d.dance.values[a * nc + c] + w * d.dance.values[b * nc + c];
  }
  const auto planted_high = [&](bool lift) {
    result<feature_set> f = extract_features(slow, scored_feature_options(lift));
    EXPECT_TRUE(f);
    std::size_t high = 0;
    for (const foot_signals* ft : {&f->left_foot, &f->right_foot})
      for (std::size_t i = f->first_frame; i < f->num_frames; ++i)
        high += ft->contact[i] && ft->height_leg[i] > 0.1;
    return high;
  };
  EXPECT_GT(planted_high(false), 20u);
  EXPECT_EQ(planted_high(true), 0u);

  std::vector<double> counts;
  for (double t : d.count_times_s) counts.push_back(t * k);
  quality_options paper;
  paper.takeoff_on_lift = false;
  result<dance_quality> take = score_dance(d.dance, d.count_times_s);
  result<dance_quality> take_paper = score_dance(d.dance, d.count_times_s, {}, paper);
  result<dance_quality> slowed = score_dance(slow, counts);
  result<dance_quality> slowed_paper = score_dance(slow, counts, {}, paper);
  ASSERT_TRUE(take && take_paper && slowed && slowed_paper);
  EXPECT_DOUBLE_EQ(take->toe_slide_leg_per_s, take_paper->toe_slide_leg_per_s);
  // Measured: the take 0.00064 leg/s; slowed, 0.0103 with the paper's rules, 0.0011 with the lift
  // rule (what is left: slowed landings seen a frame or two early).
  EXPECT_LT(slowed->toe_slide_leg_per_s, 0.3 * slowed_paper->toe_slide_leg_per_s);
  EXPECT_LT(slowed->toe_slide_leg_per_s, 2.0 * take->toe_slide_leg_per_s);
}

TEST(score_dance, json_carries_every_parameter) {
  const synth_dance d = make_dance(2);
  result<dance_quality> q = score_dance(d.dance, d.count_times_s);
  ASSERT_TRUE(q);
  const nlohmann::json j = nlohmann::json::parse(dance_quality_json(*q));
  EXPECT_EQ(j["format"], "dancecut-quality");
  EXPECT_DOUBLE_EQ(j["parameters"]["beat_sigma_s"].get<double>(), 0.05);
  EXPECT_TRUE(j["parameters"]["takeoff_on_lift"].get<bool>());
  EXPECT_DOUBLE_EQ(j["beat_align_score"].get<double>(), q->beat_align_score);
}

}  // namespace
}  // namespace dancecut
