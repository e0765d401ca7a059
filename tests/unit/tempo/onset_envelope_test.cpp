// The motion's onset envelope (onset_envelope.h): on a synthetic dance it is the 100 Hz
// "motion_novelty" signal from half a second before the dance to its end, and the beat tracker
// run on it at the dance's tempo keeps one phase against the dance's counts; without the tempo's
// signals it fails.
#include "dancecut/tempo/onset_envelope.h"

#include <gtest/gtest.h>

#include <cmath>

#include "dancecut/analysis/analysed_motion.h"
#include "dancecut/synth/dancer.h"
#include "dancecut/tempo/beat_tracker.h"

namespace dancecut {
namespace {

TEST(motion_onset_envelope, peaks_on_the_dances_counts) {
  synth_options so;
  so.bpm = 118.0;
  so.start_s = 1.5;
  so.jitter_deg = 1.0;
  so.choreography.num_phrases = 4;
  result<synth_dance> d = synthesize_dance(so);
  ASSERT_TRUE(d) << d.error().message;
  result<analysed_motion> a = analyse_motion(d->dance);
  ASSERT_TRUE(a) << a.error().describe();
  result<novelty_envelope> e = motion_onset_envelope(*a);
  ASSERT_TRUE(e) << e.error().describe();
  EXPECT_EQ(e->name, "motion_novelty");
  EXPECT_DOUBLE_EQ(e->rate_hz, 100.0);
  EXPECT_LE(e->start_s + e->duration_s(), d->dance.duration_s() + 0.02);
  EXPECT_GT(e->duration_s(), d->dance.duration_s() - so.start_s);
  for (double v : e->values) EXPECT_GE(v, 0.0);
  result<beat_track> t = track_beats(*e, so.bpm);
  ASSERT_TRUE(t);
  ASSERT_GT(t->times_s.size(), 20u);
  // At the dance's tempo, and at one phase against its counts (the motion's hits keep a fixed
  // place in the count: where in it is estimate_rhythm's down-phase step, not the envelope's).
  EXPECT_NEAR(t->bpm, so.bpm, 1.0);
  const double period = 60.0 / so.bpm;
  double c = 0.0, s = 0.0;
  for (double b : t->times_s) {
    const double phase = 2.0 * M_PI * (b - so.start_s) / period;
    c += std::cos(phase);
    s += std::sin(phase);
  }
  const double n = static_cast<double>(t->times_s.size());
  EXPECT_GT(std::hypot(c, s) / n, 0.8) << "the beats drift against the counts";
}

TEST(motion_onset_envelope, needs_the_tempo_signals) {
  synth_options so;
  so.choreography.num_phrases = 1;
  result<synth_dance> d = synthesize_dance(so);
  ASSERT_TRUE(d);
  analysis_options o;
  o.want_tempo_signals = false;
  result<analysed_motion> a = analyse_motion(d->dance, o);
  ASSERT_TRUE(a);
  EXPECT_FALSE(motion_onset_envelope(*a));
}

}  // namespace
}  // namespace dancecut
