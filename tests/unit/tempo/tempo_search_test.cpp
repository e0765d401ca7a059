// The tempi a salience supports, the channels' vote and the windowed pick
// (include/dancecut/tempo/tempo_search.h: supported_tempi, channel_vote, pick_tempo).
#include "dancecut/tempo/tempo_search.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace dancecut {
namespace {

// A salience over 100-200 BPM (1 BPM grid) with a smaller peak at 120 and a larger one at 161.
struct two_peaks {
  std::vector<double> grid, salience;
  two_peaks() {
    for (int b = 100; b <= 200; ++b) {
      grid.push_back(b);
      const double x = b;
      salience.push_back(0.5 * std::exp(-0.5 * std::pow((x - 120.0) / 3.0, 2)) +
                         std::exp(-0.5 * std::pow((x - 161.0) / 4.0, 2)));
    }
  }
};

TEST(supported_tempi, climbs_to_the_nearest_peak_and_spans_its_top) {
  const two_peaks s;
  const tempo_support up = supported_tempi(s.grid, s.salience, 166.7, 0.9);
  ASSERT_TRUE(up.found);
  EXPECT_NEAR(up.peak_bpm, 161.0, 0.1);
  // exp(-x^2/2) >= 0.9 for |x| <= 0.459: 161 +- 1.84 BPM, on the 1 BPM grid 160..162.
  EXPECT_DOUBLE_EQ(up.low_bpm, 160.0);
  EXPECT_DOUBLE_EQ(up.high_bpm, 162.0);
  EXPECT_LT(up.high_bpm, 166.7);
  // From 125 the climb reaches the smaller peak, not the larger one.
  const tempo_support low = supported_tempi(s.grid, s.salience, 125.0, 0.5);
  ASSERT_TRUE(low.found);
  EXPECT_NEAR(low.peak_bpm, 120.0, 0.1);
  EXPECT_LE(low.low_bpm, 117.0);
  EXPECT_GE(low.high_bpm, 123.0);
}

TEST(supported_tempi, nothing_outside_the_grid_or_without_salience) {
  const two_peaks s;
  EXPECT_FALSE(supported_tempi(s.grid, s.salience, 250.0, 0.9).found);
  const std::vector<double> zero(s.grid.size(), 0.0);
  EXPECT_FALSE(supported_tempi(s.grid, zero, 150.0, 0.9).found);
  EXPECT_FALSE(supported_tempi({}, {}, 150.0, 0.9).found);
}

double bump(double x, double at, double width) { return std::exp(-0.5 * std::pow((x - at) / width, 2)); }

// The composed dances' case (docs/tempo.md, "The channels vote with their peaks"): two channels
// peak sharply at 110 BPM and are moderate at 88, a third (the toe landings) is broad around 85.
// Their weighted sum peaks at 88; the vote, at 110.
struct composed_like {
  std::vector<double> grid;
  std::vector<std::vector<double>> channels{3};
  std::vector<double> weights{0.11, 0.14, 0.13};
  composed_like() {
    for (double b = 60.0; b <= 200.0; b += 0.25) {
      grid.push_back(b);
      channels[0].push_back(bump(b, 110.0, 2.0) + 0.75 * bump(b, 88.0, 4.0));
      channels[1].push_back(bump(b, 109.0, 2.0) + 0.8 * bump(b, 88.0, 4.0));
      channels[2].push_back(bump(b, 85.0, 6.0) + 0.1 * bump(b, 110.0, 3.0));
    }
  }
  std::vector<double> sum() const {
    std::vector<double> s(grid.size(), 0.0);
    for (std::size_t i = 0; i < channels.size(); ++i) {
      double mx = 0.0;
      for (double v : channels[i]) mx = std::max(mx, v);
      for (std::size_t g = 0; g < grid.size(); ++g) s[g] += weights[i] * channels[i][g] / mx;
    }
    return s;
  }
};

TEST(channel_vote, two_peaking_channels_outvote_a_broad_one) {
  const composed_like c;
  const std::vector<double> sum = c.sum();
  const auto top = static_cast<std::size_t>(std::max_element(sum.begin(), sum.end()) - sum.begin());
  ASSERT_NEAR(c.grid[top], 87.0, 2.0);  // the scenario: the summed salience prefers the slow tempo
  const double at110 = channel_vote(c.grid, c.channels, c.weights, 109.5, 0.8);
  const double at88 = channel_vote(c.grid, c.channels, c.weights, 88.0, 0.8);
  EXPECT_GT(at110, 2.0 * at88);
  // At 88 only the broad channel is within 80 % of its own maximum (channels 0 and 1 reach 0.75
  // and 0.8 of theirs there, which is no vote), and it is not at its top: a partial vote.
  EXPECT_GT(at88, 0.0);
  EXPECT_LT(at88, c.weights[2]);
  // A fraction of 0 makes every channel vote with its salience: 88 wins again, as in the sum.
  EXPECT_LT(channel_vote(c.grid, c.channels, c.weights, 109.5, 0.0),
            channel_vote(c.grid, c.channels, c.weights, 88.0, 0.0));
}

TEST(channel_vote, votes_at_an_octave_and_by_how_far_above_the_fraction) {
  std::vector<double> grid, half, at;
  for (double b = 60.0; b <= 200.0; b += 1.0) {
    grid.push_back(b);
    half.push_back(bump(b, 65.0, 2.0));  // a channel that counts every other beat of 130 BPM
    at.push_back(b == 130.0 ? 0.9 : (b == 131.0 ? 1.0 : 0.0));
  }
  const std::vector<std::vector<double>> one{half};
  EXPECT_NEAR(channel_vote(grid, one, std::vector<double>{0.3}, 130.0, 0.8), 0.3, 1e-12);  // via x1/2
  EXPECT_NEAR(channel_vote(grid, one, std::vector<double>{0.3}, 97.0, 0.8), 0.0,
              1e-12);  // no octave of 97 is 65
  // 0.9 of its maximum with the fraction at 0.8: half the weight.
  const std::vector<std::vector<double>> two{at};
  EXPECT_NEAR(channel_vote(grid, two, std::vector<double>{0.2}, 130.0, 0.8), 0.1, 1e-12);
  EXPECT_DOUBLE_EQ(channel_vote({}, two, std::vector<double>{0.2}, 130.0, 0.8), 0.0);
}

TEST(pick_tempo, a_window_restricts_the_winner_not_its_relatives) {
  const two_peaks s;
  tempo_search_options o;
  o.min_bpm = 100.0;
  o.max_bpm = 200.0;
  o.step_bpm = 1.0;
  const tempo_search_result free = pick_tempo(s.grid, s.salience, 0.5, o);
  EXPECT_NEAR(free.bpm, 161.0, 0.5);
  o.best_min_bpm = 116.0;
  o.best_max_bpm = 124.0;
  const tempo_search_result near = pick_tempo(s.grid, s.salience, 0.5, o);
  EXPECT_NEAR(near.bpm, 120.0, 0.5);
  ASSERT_FALSE(near.candidates.empty());
  EXPECT_EQ(near.candidates.front().relation, tempo_relation::best);
  EXPECT_EQ(near.salience, s.salience);  // the whole salience is kept for the later checks
}

}  // namespace
}  // namespace dancecut
