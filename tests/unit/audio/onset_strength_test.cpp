// The onset strength of a song (onset_strength.h): on a click track, the envelope peaks within
// 20 ms of every click.
#include "dancecut/audio/onset_strength.h"

#include <gtest/gtest.h>

#include <cmath>

#include "render_test_audio.h"

namespace dancecut {
namespace {

TEST(onset_strength, peaks_at_the_clicks) {
  testing::test_song t = testing::with(testing::song(120, 6), 0.5, 0.5, 0.0, false, 0.0);
  const testing::rendered_song s = testing::render_test_song(t);
  const onset_analysis a = analyse_onsets(s.clip);
  ASSERT_GT(a.onset.values.size(), 100u);
  // The envelope's maximum within +-100 ms of each click is within 20 ms of the click.
  for (double b : s.beats_s) {
    double best_v = -1.0, best_t = 0.0;
    for (std::size_t i = 0; i < a.onset.values.size(); ++i) {
      const double ti = a.onset.time_of(i);
      if (std::abs(ti - b) <= 0.1 && a.onset.values[i] > best_v) {
        best_v = a.onset.values[i];
        best_t = ti;
      }
    }
    EXPECT_NEAR(best_t, b, 0.02);
  }
}

}  // namespace
}  // namespace dancecut
