// Reading songs: WAV, FLAC, OGG/Vorbis and MP3 through libsndfile (1.2 reads all four), mixed to mono.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "dancecut/core/error.h"

namespace dancecut {

struct audio_clip {
  double sample_rate_hz = 0.0;
  std::size_t source_channels = 0;  // channels in the file (mixed to mono here)
  std::vector<float> samples;       // mono, full scale +-1
  std::string source;               // the path, for messages

  double duration_s() const;
};

// Reads and downmixes a sound file (mean of the channels). Fails with error_code::io when the file
// cannot be opened or decoded (the message carries libsndfile's reason), error_code::value when it
// holds no samples.
result<audio_clip> read_audio(const std::filesystem::path& path);

// Writes a mono 16-bit PCM WAV (tests and benchmarks render their click tracks with it).
status write_wav(const std::filesystem::path& path, const audio_clip& clip);

}  // namespace dancecut
