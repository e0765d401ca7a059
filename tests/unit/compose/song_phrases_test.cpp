// Tests of repeated-phrase finding (include/dancecut/compose/song_phrases.h) and of compose's
// repeat of a unit sequence where the song repeats (compose_options::repeat_of).
#include "dancecut/compose/song_phrases.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <numbers>
#include <tuple>

#include "dancecut/compose/compose.h"
#include "synthetic_takes.h"

namespace dancecut {
namespace {

// A song of phrases, each 8 beats at 120 BPM of tones of the given pitches (Hz) with a decaying
// envelope, plus a little noise that differs between phrases (a repeat is never sample-exact).
audio_clip song(const std::vector<std::array<double, 8>>& phrases, std::vector<double>& beats) {
  audio_clip c;
  c.sample_rate_hz = 22050.0;
  const double beat_s = 0.5, start_s = 0.25;
  const auto per_beat = static_cast<std::size_t>(beat_s * c.sample_rate_hz);
  c.samples.assign(
      static_cast<std::size_t>(start_s * c.sample_rate_hz) + phrases.size() * 8 * per_beat + per_beat, 0.0f);
  std::uint32_t noise = 12345;
  beats.clear();
  for (std::size_t p = 0; p < phrases.size(); ++p) {
    for (std::size_t b = 0; b < 8; ++b) {
      const double t0 = start_s + static_cast<double>(p * 8 + b) * beat_s;
      beats.push_back(t0);
      const auto s0 = static_cast<std::size_t>(t0 * c.sample_rate_hz);
      for (std::size_t i = 0; i < per_beat; ++i) {
        const double t = static_cast<double>(i) / c.sample_rate_hz;
        noise = noise * 1664525u + 1013904223u;
        const double n = (static_cast<double>(noise >> 8) / 16777216.0 - 0.5) * 0.02;
        c.samples[s0 + i] = static_cast<float>(
            0.5 * std::exp(-6.0 * t) * std::sin(2 * std::numbers::pi * phrases[p][b] * t) + n);
      }
    }
  }
  beats.push_back(start_s + static_cast<double>(phrases.size() * 8) * beat_s);
  return c;
}

TEST(song_phrases, a_repeated_phrase_is_found_and_others_are_not) {
  const std::array<double, 8> a{440, 550, 660, 440, 880, 660, 550, 440},
      b{300, 300, 1200, 1200, 300, 1200, 300, 1200}, c{700, 350, 900, 250, 1500, 200, 1000, 600};
  std::vector<double> beats;
  const audio_clip s = song({a, b, a, c, b}, beats);
  result<std::vector<int>> r = find_repeated_phrases(s, beats, 5);
  ASSERT_TRUE(r) << r.error().describe();
  EXPECT_EQ(*r, (std::vector<int>{-1, -1, 0, -1, 1}));
}

TEST(song_phrases, refuses_too_few_beats) {
  std::vector<double> beats;
  const audio_clip s = song({{440, 440, 440, 440, 440, 440, 440, 440}}, beats);
  EXPECT_FALSE(find_repeated_phrases(s, beats, 2));
  phrase_repeat_options o;
  o.min_correlation = 1.5;
  EXPECT_FALSE(find_repeated_phrases(s, beats, 1, o));
}

TEST(compose_repeat, repeated_phrases_dance_the_same_units) {
  const std::vector<compose_take> takes{testing::synthetic_compose_take(21, 115.0),
                                        testing::synthetic_compose_take(22, 125.0)};
  compose_options o;
  o.bpm = 120.0;
  o.counts = 40;
  o.repeat_of = {-1, -1, 0, 1, -1};
  result<std::vector<composed_dance>> r = compose_dances(takes, o);
  ASSERT_TRUE(r) << r.error().describe();
  const auto phrase_units = [&](std::size_t k) {
    std::vector<std::tuple<std::size_t, bool, std::size_t, std::size_t>> out;
    for (const compose_slot& s : r->front().slots)
      if (s.target_first_count / 8 == k)
        out.emplace_back(s.unit_id, s.mirrored, s.num_counts, s.target_first_count % 8);
    return out;
  };
  EXPECT_EQ(phrase_units(2), phrase_units(0));
  EXPECT_EQ(phrase_units(3), phrase_units(1));
  EXPECT_NE(phrase_units(1), phrase_units(0));
  for (const compose_slot& s : r->front().slots)
    EXPECT_EQ(s.repeats_phrase, o.repeat_of[s.target_first_count / 8]);
  o.repeat_of = {-1, 2, -1, -1, -1};  // a phrase cannot repeat a later one
  EXPECT_FALSE(compose_dances(takes, o));
}

}  // namespace
}  // namespace dancecut
