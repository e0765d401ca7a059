// Reading and writing songs (audio_file.h): a missing file is an I/O error naming it; a WAV
// written and read back keeps its rate and its samples (16-bit).
#include "dancecut/audio/audio_file.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "render_test_audio.h"

namespace dancecut {
namespace {

std::filesystem::path scratch(const std::string& name) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "dancecut_audio_tests";
  std::filesystem::create_directories(dir);
  return dir / name;
}

TEST(audio_file, missing_file_is_an_io_error_naming_the_file) {
  result<audio_clip> a = read_audio(scratch("does_not_exist.wav"));
  ASSERT_FALSE(a);
  EXPECT_EQ(a.error().code, error_code::io);
  EXPECT_NE(a.error().file.find("does_not_exist.wav"), std::string::npos);
}

TEST(audio_file, wav_round_trip_keeps_rate_and_samples) {
  testing::rendered_song s = testing::render_test_song(testing::song(120, 2));
  const std::filesystem::path p = scratch("round_trip.wav");
  ASSERT_TRUE(write_wav(p, s.clip));
  result<audio_clip> a = read_audio(p);
  ASSERT_TRUE(a) << a.error().message;
  EXPECT_EQ(a->sample_rate_hz, s.clip.sample_rate_hz);
  ASSERT_EQ(a->samples.size(), s.clip.samples.size());
  for (std::size_t i = 0; i < a->samples.size(); i += 97)
    EXPECT_NEAR(a->samples[i], s.clip.samples[i], 1.0 / 16384.0);
}

}  // namespace
}  // namespace dancecut
