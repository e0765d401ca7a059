// The Shiratori baseline end to end on a motion whose Weight Effort minima are known (issue 12
// section 4): a joint turns with an angular speed shaped as a "V" around chosen moments, so the
// Weight Effort's minima are at those moments. The chain (angular speed per frame, the smoothing,
// the minimum search, the move onto the nearest count) must put each minimum on its frame and on
// its nearest count: no smoothing delay, no half-frame shift, no count off by one.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "dancecut/features/feature_set.h"
#include "dancecut/segment/count_grid.h"
#include "dancecut/segment/segmentation.h"
#include "dancecut/synth/perfume_skeleton.h"

namespace dancecut {
namespace {

std::size_t channel_of(const skeleton& s, const char* joint, channel c) {
  const auto p = static_cast<std::size_t>(s.find(joint));
  for (std::size_t i = 0; i < s.channel_count[p]; ++i)
    if (s.channels[s.channel_begin[p] + i] == c) return s.channel_begin[p] + i;
  ADD_FAILURE() << joint << " has no such channel";
  return 0;
}

constexpr double k_fps = 40.0, k_bpm = 130.0, k_start_s = 1.0;
constexpr double k_beat_s = 60.0 / k_bpm;  // 18.46 frames: counts fall between frames

// Frame 0 all zero, then the left elbow turns about its own axis with angular
// speed 0.5 + 4 |t - nearest minimum| rad/s (a "V" at each minimum, a peak half way between).
motion v_motion(const std::vector<double>& minima_s, double duration_s) {
  motion m;
  m.skeleton = perfume_like_skeleton();
  m.frame_time_s = 1.0 / k_fps;
  m.num_frames = static_cast<std::size_t>(duration_s * k_fps);
  m.source = "v_motion";
  const std::size_t nc = m.skeleton.num_channels();
  m.values.assign(m.num_frames * nc, 0.0);
  const std::size_t elbow = channel_of(m.skeleton, "LeftElbow", channel::y_rotation);
  const std::size_t root_y = channel_of(m.skeleton, "Hips", channel::y_position);
  const auto speed = [&](double t) {
    double d = 1e9;
    for (double s : minima_s) d = std::min(d, std::abs(t - s));
    return 0.5 + 4.0 * d;
  };
  // The angle integrated finely (100 steps a frame) so each frame's angle is exact to 1e-6 rad.
  double angle_rad = 0.0, t = 0.0;
  const double h = m.frame_time_s / 100.0;
  for (std::size_t f = 1; f < m.num_frames; ++f) {
    while (t < static_cast<double>(f) * m.frame_time_s - 1e-12) {
      angle_rad += h * 0.5 * (speed(t) + speed(t + h));
      t += h;
    }
    auto fr = m.frame(f);
    fr[root_y] = 90.0;
    fr[elbow] = std::fmod(angle_rad * 180.0 / 3.14159265358979323846, 360.0);
  }
  return m;
}

TEST(shiratori, minima_of_a_known_signal_land_on_their_frames_and_nearest_counts) {
  // Minima on count 3, 0.4 count after count 7 (nearest: 7), 0.6 count after count 11 (nearest:
  // 12), 0.3 count before count 16 and on count 20 (times from count 0 at 1 s).
  const std::vector<double> counts = {3.0, 7.4, 11.6, 15.7, 20.0};
  std::vector<double> minima_s;
  for (double c : counts) minima_s.push_back(k_start_s + c * k_beat_s);
  const motion m = v_motion(minima_s, k_start_s + 23.0 * k_beat_s);
  auto f = extract_features(m);
  ASSERT_TRUE(f) << f.error().describe();
  ASSERT_EQ(f->effort_minima.size(), counts.size());
  for (std::size_t i = 0; i < counts.size(); ++i) {
    // The nearest frame to the true minimum (the V is symmetric, the smoothing too).
    EXPECT_NEAR(static_cast<double>(f->effort_minima[i]), minima_s[i] * k_fps, 0.5 + 1e-9) << "minimum " << i;
  }
  auto g = count_grid::from_tempo(k_bpm, k_start_s, m.frame_time_s, m.num_frames);
  ASSERT_TRUE(g) << g.error().describe();
  segment_options o;
  o.which = method::shiratori;
  auto s = segment(*f, *g, o);
  ASSERT_TRUE(s) << s.error().describe();
  std::vector<std::size_t> got;
  for (const boundary& b : s->boundaries) {
    got.push_back(b.count);
    EXPECT_EQ(b.cues, static_cast<std::uint32_t>(cue_effort));
  }
  EXPECT_EQ(got, (std::vector<std::size_t>{3, 7, 12, 16, 20}));
}

TEST(shiratori, a_wider_smoothing_does_not_delay_the_minima) {
  // The Gaussian is centred: a sigma 3x the default moves no minimum by more than a frame.
  const std::vector<double> minima_s = {2.0, 3.5, 5.2};
  const motion m = v_motion(minima_s, 6.5);
  feature_options wide;
  wide.effort_smoothing_s = 0.3;
  auto f = extract_features(m, wide);
  ASSERT_TRUE(f) << f.error().describe();
  ASSERT_EQ(f->effort_minima.size(), minima_s.size());
  for (std::size_t i = 0; i < minima_s.size(); ++i)
    EXPECT_NEAR(static_cast<double>(f->effort_minima[i]), minima_s[i] * k_fps, 1.0) << "minimum " << i;
}

}  // namespace
}  // namespace dancecut
