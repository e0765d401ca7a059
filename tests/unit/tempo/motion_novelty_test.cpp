// The motion's novelty channels (include/dancecut/tempo/motion_novelty.h) on a synthetic dance.
#include "dancecut/tempo/motion_novelty.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <vector>

#include "analysis/detail/pose_pass.h"
#include "dancecut/features/signal.h"
#include "dancecut/skeleton/body.h"
#include "dancecut/synth/dancer.h"

namespace dancecut {
namespace {

TEST(motion_signals, channels_come_in_the_order_of_their_kinds) {
  synth_options so;
  so.bpm = 120.0;
  so.fps = 60.0;
  so.choreography.num_phrases = 2;
  result<synth_dance> d = synthesize_dance(so);
  ASSERT_TRUE(d) << d.error().message;
  result<motion_signals> s = compute_motion_signals(d->dance);
  ASSERT_TRUE(s) << s.error().message;
  ASSERT_EQ(s->channels.size(), k_motion_channel_count);
  for (std::size_t i = 0; i < k_motion_channel_count; ++i) {
    EXPECT_EQ(s->channels[i].name, motion_channel_name(static_cast<motion_channel>(i))) << i;
    EXPECT_EQ(s->channels[i].values.size(), s->body_speed_height_per_s.size()) << i;
  }
  EXPECT_EQ(motion_channel_name(motion_channel::hip_bounce), "hip_bounce");
  EXPECT_FALSE(s->landing_times_s.empty());
}

// A take long enough (over 8192 analysed frames) for the trajectories to go in chunks of frames
// on the cores: the body speed and the displacement from the opening pose are, bit for bit, the
// ones computed over the whole signal at once, point after point (their definition in
// motion_novelty.h, written out here as the reference).
TEST(motion_signals, long_take_in_chunks_equals_the_whole_signal_at_once) {
  synth_options so;
  so.bpm = 128.0;
  so.fps = 120.0;
  so.jitter_deg = 1.0;
  so.choreography.num_phrases = 20;
  result<synth_dance> d = synthesize_dance(so);
  ASSERT_TRUE(d) << d.error().message;
  const motion& m = d->dance;
  const body_roles roles = find_body_roles(m);
  const reference_pose ref = detect_reference_pose(m);
  const std::size_t first = ref.present ? ref.frame + 1 : 0;
  const std::size_t np = m.skeleton.num_points();
  ASSERT_GE(m.num_frames - first, 8192u) << "too short to be cut into chunks";
  result<motion_signals> s = compute_motion_signals(m);
  ASSERT_TRUE(s) << s.error().message;

  const std::vector<std::uint8_t> every(np, 1);
  const detail::pose_pass pass = detail::run_pose_pass(m, every, np, first);
  const motion_signal_options o;
  const double height = measure_body(m, roles).height, sigma = o.smooth_s * m.fps(), dt = m.frame_time_s;
  const std::size_t n = pass.num_frames, k_open = static_cast<std::size_t>(std::round(0.25 * m.fps()));
  std::vector<double> speed(n, 0.0), distance(n, 0.0);
  for (std::size_t j = 0; j < np; ++j) {
    std::array<std::vector<double>, 3> tj, v;
    std::array<double, 3> open = {0.0, 0.0, 0.0};
    for (std::size_t a = 0; a < 3; ++a) {
      tj[a].resize(n);
      v[a].resize(n);
      gaussian_smooth(pass.axis(j, static_cast<int>(a)), sigma, tj[a]);
      derivative(tj[a], dt, v[a]);
      for (std::size_t f = 0; f < k_open; ++f) open[a] += tj[a][f] / static_cast<double>(k_open);
    }
    for (std::size_t f = 0; f < n; ++f) {
      speed[f] += std::sqrt(v[0][f] * v[0][f] + v[1][f] * v[1][f] + v[2][f] * v[2][f]) / height /
                  static_cast<double>(np);
      double d2 = 0.0;
      for (std::size_t a = 0; a < 3; ++a) d2 += (tj[a][f] - open[a]) * (tj[a][f] - open[a]);
      distance[f] += std::sqrt(d2);
    }
  }
  ASSERT_EQ(s->body_speed_height_per_s.size(), n);
  ASSERT_EQ(s->displacement_height.size(), n);
  std::size_t speed_differ = 0, distance_differ = 0;
  for (std::size_t f = 0; f < n; ++f) {
    speed_differ += s->body_speed_height_per_s[f] != speed[f] ? 1 : 0;
    distance_differ += s->displacement_height[f] != distance[f] / static_cast<double>(np) / height ? 1 : 0;
  }
  EXPECT_EQ(speed_differ, 0u) << "frames whose body speed differs from the whole-signal computation";
  EXPECT_EQ(distance_differ, 0u) << "frames whose displacement differs from the whole-signal computation";
}

// find_dance_start on displacement signals (body heights, 60 fps): a held pose with sway, then the
// dance; and a dance that leaves its opening pose at 1.1 s but keeps coming back near it (as
// dances composed from synthetic takes do, docs/tempo.md "The octave and the comb on composed
// dances"): its "lead-in" goes 2.3 times the threshold away, no still pose.
motion_signals displacement_signal(const std::vector<double>& d) {
  motion_signals s;
  s.frame_rate_hz = 60.0;
  s.displacement_height = d;
  return s;
}

TEST(find_dance_start, a_still_lead_in_ends_where_the_dance_leaves_it_for_good) {
  std::vector<double> d(600, 0.0);  // 10 s
  for (std::size_t f = 0; f < d.size(); ++f) {
    const double t = static_cast<double>(f) / 60.0;
    d[f] = t < 2.0 ? 0.02 + 0.014 * std::sin(7.0 * t)
                   : 0.1;  // sway up to 0.034 (jitter's 1.13x), then the dance
  }
  double confidence = 0.0;
  EXPECT_NEAR(find_dance_start(displacement_signal(d), 0.03, confidence), 2.0,
              0.1);  // the sway's last rise into it
}

TEST(find_dance_start, a_dance_coming_back_near_its_opening_pose_starts_where_it_first_leaves_it) {
  std::vector<double> d(1200, 0.0);  // 20 s: still to 1.1 s, then in and out of the pose, then away
  for (std::size_t f = 0; f < d.size(); ++f) {
    const double t = static_cast<double>(f) / 60.0;
    if (t >= 1.1 && t < 12.0)
      d[f] = 0.035 + 0.035 * std::sin(2.0 * 3.14159265358979 * 1.5 * (t - 1.1));  // 0 .. 0.07
    if (t >= 12.0) d[f] = 0.1;
  }
  double confidence = 0.0;
  EXPECT_NEAR(find_dance_start(displacement_signal(d), 0.03, confidence), 1.1, 0.05)
      << "the departure that stays comes at 12 s, but the body was moving from 1.1 s";
}

}  // namespace
}  // namespace dancecut
