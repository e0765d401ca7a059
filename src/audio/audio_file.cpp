// Reading and writing sound files through libsndfile (include/dancecut/audio/audio_file.h).
#include "dancecut/audio/audio_file.h"

#include "dancecut/core/format.h"

#include <sndfile.h>

#include <algorithm>
#include <cmath>
#include <memory>

namespace dancecut {

double audio_clip::duration_s() const {
  return sample_rate_hz > 0.0 ? static_cast<double>(samples.size()) / sample_rate_hz : 0.0;
}

result<audio_clip> read_audio(const std::filesystem::path& path) {
  SF_INFO info{};
  SNDFILE* raw = sf_open(path.c_str(), SFM_READ, &info);
  if (raw == nullptr) {
    error e = make_error(error_code::io, std::string("cannot read the sound file: ") + sf_strerror(nullptr) +
                                             " (expected WAV, FLAC, OGG or MP3 that libsndfile can decode)");
    e.file = path.string();
    return e;
  }
  const std::unique_ptr<SNDFILE, int (*)(SNDFILE*)> file(raw, sf_close);
  if (info.channels <= 0 || info.samplerate <= 0) {
    error e = make_error(error_code::value, "the sound file has " + std::to_string(info.channels) + " channels at " +
                                                std::to_string(info.samplerate) + " Hz; expected >= 1 channel at > 0 Hz");
    e.file = path.string();
    return e;
  }
  audio_clip clip;
  clip.sample_rate_hz = info.samplerate;
  clip.source_channels = static_cast<std::size_t>(info.channels);
  clip.source = path.string();
  const auto ch = static_cast<std::size_t>(info.channels);
  std::vector<float> block(4096 * ch);
  if (info.frames > 0) clip.samples.reserve(static_cast<std::size_t>(info.frames));
  for (;;) {
    const sf_count_t got = sf_readf_float(file.get(), block.data(), 4096);
    if (got <= 0) break;
    for (sf_count_t f = 0; f < got; ++f) {
      float acc = 0.0f;
      for (std::size_t c = 0; c < ch; ++c) acc += block[static_cast<std::size_t>(f) * ch + c];
      // A float WAV can hold NaN or Inf: every later level would be NaN ("silent at nan dBFS").
      if (!std::isfinite(acc)) {
        const std::size_t at = clip.samples.size();
        error e = make_error(error_code::value, "sample " + std::to_string(at) + " (at " +
                                                    format_fixed(static_cast<double>(at) / info.samplerate, 3) +
                                                    " s) is not a finite number (NaN or Inf); expected audio samples");
        e.file = path.string();
        return e;
      }
      clip.samples.push_back(acc / static_cast<float>(ch));
    }
  }
  if (sf_error(file.get()) != SF_ERR_NO_ERROR) {
    error e = make_error(error_code::io, std::string("decoding failed: ") + sf_strerror(file.get()));
    e.file = path.string();
    return e;
  }
  if (clip.samples.empty()) {
    error e = make_error(error_code::value, "the sound file holds no samples; expected audio");
    e.file = path.string();
    return e;
  }
  return clip;
}

status write_wav(const std::filesystem::path& path, const audio_clip& clip) {
  SF_INFO info{};
  info.samplerate = static_cast<int>(std::lround(clip.sample_rate_hz));
  info.channels = 1;
  info.format = SF_FORMAT_WAV | SF_FORMAT_PCM_16;
  SNDFILE* raw = sf_open(path.c_str(), SFM_WRITE, &info);
  if (raw == nullptr) {
    error e = make_error(error_code::io, std::string("cannot write the sound file: ") + sf_strerror(nullptr));
    e.file = path.string();
    return e;
  }
  const std::unique_ptr<SNDFILE, int (*)(SNDFILE*)> file(raw, sf_close);
  sf_command(file.get(), SFC_SET_CLIPPING, nullptr, SF_TRUE);
  const auto n = static_cast<sf_count_t>(clip.samples.size());
  if (sf_writef_float(file.get(), clip.samples.data(), n) != n) {
    error e = make_error(error_code::io, std::string("writing failed: ") + sf_strerror(file.get()));
    e.file = path.string();
    return e;
  }
  return ok_status();
}

}  // namespace dancecut
