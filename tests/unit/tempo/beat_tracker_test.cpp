// Dynamic-programming beat tracking (beat_tracker.h) on envelopes whose beats are known: an
// impulse train is tracked on its impulses at its tempo, leading silence is trimmed, the off-beat
// and parity ratios read what the envelope holds between and on alternate beats, the time window
// is kept, degenerate envelopes give no beats, and bad arguments are value errors.
#include "dancecut/tempo/beat_tracker.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace dancecut {
namespace {

// 100 Hz, `seconds` long; an impulse of height `h(k)` at first_s + k * 60 / bpm.
template <class Height>
novelty_envelope impulses(double bpm, double first_s, double seconds, Height h) {
  novelty_envelope e;
  e.rate_hz = 100.0;
  e.values.assign(static_cast<std::size_t>(seconds * e.rate_hz), 0.0);
  const double p = 60.0 / bpm;
  for (int k = 0;; ++k) {
    const auto i = static_cast<std::size_t>(std::lround((first_s + k * p) * e.rate_hz));
    if (i >= e.values.size()) break;
    e.values[i] = h(k);
  }
  return e;
}

novelty_envelope impulses(double bpm, double first_s, double seconds) {
  return impulses(bpm, first_s, seconds, [](int) { return 1.0; });
}

TEST(track_beats, follows_an_impulse_train_at_its_tempo) {
  const novelty_envelope e = impulses(120.0, 0.3, 20.0);
  result<beat_track> t = track_beats(e, 120.0);
  ASSERT_TRUE(t) << t.error().describe();
  ASSERT_GE(t->times_s.size(), 38u);
  for (double b : t->times_s) {
    const double k = std::round((b - 0.3) / 0.5);
    EXPECT_NEAR(b, 0.3 + 0.5 * k, 0.011) << b;
  }
  EXPECT_NEAR(t->bpm, 120.0, 0.1);
  EXPECT_NEAR(fit_bpm(t->times_s), t->bpm, 1e-9);
  EXPECT_GT(t->score, 0.9);           // every beat on an impulse (the envelope's 95th percentile is 0)
  EXPECT_LT(t->offbeat_ratio, 0.05);  // nothing between the beats
  EXPECT_NEAR(t->parity_ratio, 1.0, 0.05);
  ASSERT_EQ(t->strength.size(), t->times_s.size());
  ASSERT_EQ(t->envelope_at_beat.size(), t->times_s.size());
}

TEST(track_beats, reads_off_beats_and_alternate_beats) {
  // Eighth notes at half height: tracked at 120, the half-way points hold half the beats'.
  novelty_envelope eighths = impulses(240.0, 0.3, 20.0, [](int k) { return k % 2 == 0 ? 1.0 : 0.5; });
  result<beat_track> t = track_beats(eighths, 120.0);
  ASSERT_TRUE(t);
  EXPECT_NEAR(t->offbeat_ratio, 0.5, 0.1);
  // Accents on every other beat: the weaker parity holds a third of the stronger's.
  novelty_envelope accents = impulses(120.0, 0.3, 20.0, [](int k) { return k % 2 == 0 ? 3.0 : 1.0; });
  result<beat_track> a = track_beats(accents, 120.0);
  ASSERT_TRUE(a);
  EXPECT_NEAR(a->parity_ratio, 1.0 / 3.0, 0.1);
  const double first = a->times_s[a->strong_parity];
  EXPECT_NEAR(std::fmod(first - 0.3 + 1e-6, 1.0), 0.0, 0.02) << "the strong parity starts on an accent";
}

TEST(track_beats, trims_leading_silence_and_keeps_to_the_window) {
  const novelty_envelope e = impulses(100.0, 5.0, 20.0);  // silence for 5 s
  result<beat_track> t = track_beats(e, 100.0);
  ASSERT_TRUE(t);
  ASSERT_FALSE(t->times_s.empty());
  EXPECT_GT(t->times_s.front(), 5.0 - 0.011);
  beat_track_options w;
  w.begin_s = 8.0;
  w.end_s = 14.0;
  result<beat_track> inside = track_beats(e, 100.0, w);
  ASSERT_TRUE(inside);
  ASSERT_FALSE(inside->times_s.empty());
  EXPECT_GE(inside->times_s.front(), 8.0 - 0.011);
  EXPECT_LE(inside->times_s.back(), 14.0 + 0.011);
}

TEST(track_beats, degenerate_envelopes_give_no_beats) {
  novelty_envelope silent;
  silent.rate_hz = 100.0;
  silent.values.assign(2000, 0.0);
  result<beat_track> s = track_beats(silent, 120.0);
  ASSERT_TRUE(s);
  EXPECT_TRUE(s->times_s.empty());
  const novelty_envelope shorter = impulses(120.0, 0.1, 0.9);  // under two periods
  result<beat_track> t = track_beats(shorter, 120.0);
  ASSERT_TRUE(t);
  EXPECT_TRUE(t->times_s.empty());
}

TEST(track_beats, bad_arguments_are_value_errors) {
  const novelty_envelope e = impulses(120.0, 0.3, 10.0);
  for (double bpm :
       {0.0, -60.0, std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()}) {
    result<beat_track> t = track_beats(e, bpm);
    ASSERT_FALSE(t) << bpm;
    EXPECT_EQ(t.error().code, error_code::value);
  }
  novelty_envelope no_rate = e;
  no_rate.rate_hz = 0.0;
  EXPECT_FALSE(track_beats(no_rate, 120.0));
  beat_track_options o;
  o.tightness = -1.0;
  result<beat_track> t = track_beats(e, 120.0, o);
  ASSERT_FALSE(t);
  EXPECT_NE(t.error().message.find("tightness"), std::string::npos) << t.error().describe();
}

TEST(fit_bpm, least_squares_tempo_of_beat_times) {
  EXPECT_NEAR(fit_bpm({0.0, 0.5, 1.0, 1.5}), 120.0, 1e-9);
  EXPECT_NEAR(fit_bpm({1.0, 1.49, 2.01, 2.5}), 60.0 / 0.5, 1.0);
  EXPECT_EQ(fit_bpm({}), 0.0);
  EXPECT_EQ(fit_bpm({3.0}), 0.0);
}

}  // namespace
}  // namespace dancecut
