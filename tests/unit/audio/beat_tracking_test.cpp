// Beat tracking on songs the tests render themselves (render_test_audio.h): drum patterns and
// click tracks at known tempi, with swing, tempo drift, a silent intro and noise. The issue's
// targets: beat F-measure within +-70 ms (MIREX) and tempo within 0.5 BPM.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <ostream>
#include <string>

#include "dancecut/audio/audio_file.h"
#include "dancecut/audio/onset_strength.h"
#include "dancecut/synth/dancer.h"
#include "dancecut/tempo/rhythm.h"
#include "render_test_audio.h"

namespace dancecut {
namespace {

constexpr double k_min_f_measure = 0.9;   // MIREX F-measure at +-70 ms
constexpr double k_tempo_tolerance_bpm = 0.5;

std::filesystem::path scratch(const std::string& name) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "dancecut_audio_tests";
  std::filesystem::create_directories(dir);
  return dir / name;
}

struct song_case {
  const char* name;
  testing::test_song song;
};

void PrintTo(const song_case& c, std::ostream* os) { *os << c.name; }
class rendered_song_case : public ::testing::TestWithParam<song_case> {};

TEST_P(rendered_song_case, beats_within_70_ms_and_tempo_within_half_a_bpm) {
  const song_case& c = GetParam();
  const testing::rendered_song s = testing::render_test_song(c.song);
  const std::filesystem::path path = scratch(std::string(c.name) + ".wav");
  ASSERT_TRUE(write_wav(path, s.clip));
  result<rhythm_estimate> r = estimate_rhythm_from_audio(path);
  ASSERT_TRUE(r) << r.error().message;
  const double truth_bpm = testing::beats_bpm(s.beats_s);
  const double f = testing::beat_f_measure(s.beats_s, r->beat_times_s);
  std::printf("%-22s true %.2f BPM  estimated %.2f BPM  F %.3f  count 0 %.3f s (first beat %.3f s)\n", c.name, truth_bpm,
              r->bpm, f, r->count0_s, s.beats_s.front());
  EXPECT_NEAR(r->bpm, truth_bpm, k_tempo_tolerance_bpm);
  EXPECT_GE(f, k_min_f_measure);
  EXPECT_NEAR(r->count0_s, s.beats_s.front(), 0.07) << "count 0 is the first beat after the intro";
}

testing::test_song song(double bpm, double duration_s) {
  testing::test_song s;
  s.bpm_start = s.bpm_end = bpm;
  s.duration_s = duration_s;
  return s;
}
testing::test_song with(testing::test_song s, double intro_s, double swing, double drift_to, bool drums, double noise) {
  s.intro_s = intro_s;
  s.swing = swing;
  if (drift_to > 0.0) s.bpm_end = drift_to;
  s.drums = drums;
  s.noise = noise;
  return s;
}

INSTANTIATE_TEST_SUITE_P(
    songs, rendered_song_case,
    ::testing::Values(song_case{"drums_120", song(120, 20)}, song_case{"drums_72", song(72, 24)},
                      song_case{"drums_96", song(96, 20)}, song_case{"drums_174", song(174, 20)},
                      song_case{"clicks_130", with(song(130, 20), 0.0, 0.5, 0.0, false, 0.0)},
                      song_case{"swing_110", with(song(110, 20), 0.0, 0.667, 0.0, true, 0.0)},
                      song_case{"drift_118_to_126", with(song(118, 30), 0.0, 0.5, 126.0, true, 0.0)},
                      song_case{"intro_3s_140", with(song(140, 20), 3.0, 0.5, 0.0, true, 0.0)},
                      song_case{"noisy_100", with(song(100, 20), 1.0, 0.5, 0.0, true, 0.05)}),
    [](const ::testing::TestParamInfo<song_case>& i) { return std::string(i.param.name); });

TEST(audio_file, missing_file_is_an_io_error_naming_the_file) {
  result<audio_clip> a = read_audio(scratch("does_not_exist.wav"));
  ASSERT_FALSE(a);
  EXPECT_EQ(a.error().code, error_code::io);
  EXPECT_NE(a.error().file.find("does_not_exist.wav"), std::string::npos);
}

TEST(audio_file, wav_round_trip_keeps_rate_and_samples) {
  testing::rendered_song s = testing::render_test_song(song(120, 2));
  const std::filesystem::path p = scratch("round_trip.wav");
  ASSERT_TRUE(write_wav(p, s.clip));
  result<audio_clip> a = read_audio(p);
  ASSERT_TRUE(a) << a.error().message;
  EXPECT_EQ(a->sample_rate_hz, s.clip.sample_rate_hz);
  ASSERT_EQ(a->samples.size(), s.clip.samples.size());
  for (std::size_t i = 0; i < a->samples.size(); i += 97) EXPECT_NEAR(a->samples[i], s.clip.samples[i], 1.0 / 16384.0);
}

TEST(rhythm_from_audio, silent_song_is_a_value_error) {
  audio_clip silent;
  silent.sample_rate_hz = 22050.0;
  silent.samples.assign(22050 * 6, 0.0f);
  const std::filesystem::path p = scratch("silent.wav");
  ASSERT_TRUE(write_wav(p, silent));
  result<rhythm_estimate> r = estimate_rhythm_from_audio(p);
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().code, error_code::value);
  EXPECT_NE(r.error().message.find("silent"), std::string::npos) << r.error().message;
}

TEST(onset_strength, peaks_at_the_clicks) {
  testing::test_song t = with(song(120, 6), 0.5, 0.5, 0.0, false, 0.0);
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

// Combined: a synthetic dance and a click track on its counts. In sync, the audio beats are used
// and the sync check agrees; with the song 0.15 s late, the disagreement is reported with the
// offset that fixes it.
testing::rendered_song song_for(const synth_dance& d, double bpm, double late_s) {
  testing::test_song t = song(bpm, d.dance.duration_s() + late_s);
  const double p = 60.0 / bpm;
  t.intro_s = std::fmod(d.count_times_s.front() + late_s, p);
  t.drums = true;
  return testing::render_test_song(t);
}

TEST(rhythm_combined, in_sync_song_agrees_and_wins_timing) {
  synth_options so;
  so.bpm = 120.0;
  so.choreography.seed = 4;
  so.jitter_deg = 0.5;
  result<synth_dance> d = synthesize_dance(so);
  ASSERT_TRUE(d);
  const testing::rendered_song s = song_for(*d, so.bpm, 0.0);
  const std::filesystem::path p = scratch("combined_sync.wav");
  ASSERT_TRUE(write_wav(p, s.clip));
  result<rhythm_estimate> r = estimate_rhythm_combined(d->dance, p);
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_NEAR(r->bpm, 120.0, 0.5);
  EXPECT_TRUE(r->sync.checked);
  EXPECT_TRUE(r->sync.tempo_agrees) << r->sync.note;
  EXPECT_TRUE(r->sync.phase_agrees) << r->sync.note;
  EXPECT_NEAR(r->count0_s, so.start_s, 0.07);
}

TEST(rhythm_combined, late_song_is_reported_with_its_offset) {
  synth_options so;
  so.bpm = 120.0;
  so.choreography.seed = 4;
  result<synth_dance> d = synthesize_dance(so);
  ASSERT_TRUE(d);
  const double late_s = 0.15;
  const testing::rendered_song s = song_for(*d, so.bpm, late_s);
  const std::filesystem::path p = scratch("combined_late.wav");
  ASSERT_TRUE(write_wav(p, s.clip));
  result<rhythm_estimate> r = estimate_rhythm_combined(d->dance, p);
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_TRUE(r->sync.tempo_agrees) << r->sync.note;
  EXPECT_FALSE(r->sync.phase_agrees) << r->sync.note;
  EXPECT_NEAR(r->sync.suggested_offset_s, late_s, 0.05) << r->sync.note;
  // With the suggested offset, they agree.
  rhythm_options o;
  o.audio_offset_s = r->sync.suggested_offset_s;
  result<rhythm_estimate> again = estimate_rhythm_combined(d->dance, p, o);
  ASSERT_TRUE(again);
  EXPECT_TRUE(again->sync.phase_agrees) << again->sync.note;
  EXPECT_NEAR(again->count0_s, so.start_s, 0.07);
}

}  // namespace
}  // namespace dancecut

namespace dancecut {
namespace {

// Phrase starts from the audio: a crash cymbal on count 1 of every 8-count, the first one on the
// 4th beat of the song (beat index 3), so the phrase offset is 3.
TEST(rhythm_from_audio, crash_on_count_one_gives_the_phrase_offset) {
  testing::test_song t = song(124, 40);
  for (int b = 3; b < 90; b += 8) t.crash_beats.push_back(b);
  const testing::rendered_song s = testing::render_test_song(t);
  const std::filesystem::path p = scratch("crash_phrases.wav");
  ASSERT_TRUE(write_wav(p, s.clip));
  result<rhythm_estimate> r = estimate_rhythm_from_audio(p);
  ASSERT_TRUE(r) << r.error().message;
  ASSERT_GE(r->beat_times_s.size(), 16u);
  ASSERT_NEAR(r->beat_times_s.front(), s.beats_s.front(), 0.07);
  EXPECT_EQ(r->phrase_offset_beats, 3u) << estimate_origin_text(r->phrase_origin);
  EXPECT_GE(r->phrase_origin.confidence, 0.5);
  EXPECT_TRUE(r->shifts.empty());
}

}  // namespace
}  // namespace dancecut
