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

INSTANTIATE_TEST_SUITE_P(
    songs, rendered_song_case,
    ::testing::Values(
        song_case{"drums_120", testing::song(120, 20)}, song_case{"drums_72", testing::song(72, 24)},
        song_case{"drums_96", testing::song(96, 20)}, song_case{"drums_174", testing::song(174, 20)},
        song_case{"clicks_130", testing::with(testing::song(130, 20), 0.0, 0.5, 0.0, false, 0.0)},
        song_case{"swing_110", testing::with(testing::song(110, 20), 0.0, 0.667, 0.0, true, 0.0)},
        song_case{"drift_118_to_126", testing::with(testing::song(118, 30), 0.0, 0.5, 126.0, true, 0.0)},
        song_case{"intro_3s_140", testing::with(testing::song(140, 20), 3.0, 0.5, 0.0, true, 0.0)},
        song_case{"noisy_100", testing::with(testing::song(100, 20), 1.0, 0.5, 0.0, true, 0.05)}),
    [](const ::testing::TestParamInfo<song_case>& i) { return std::string(i.param.name); });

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

// Combined: a synthetic dance and a click track on its counts. In sync, the audio beats are used
// and the sync check agrees; with the song 0.15 s late, the disagreement is reported with the
// offset that fixes it.
testing::rendered_song song_for(const synth_dance& d, double bpm, double late_s) {
  testing::test_song t = testing::song(bpm, d.dance.duration_s() + late_s);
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
  testing::test_song t = testing::song(124, 40);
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
