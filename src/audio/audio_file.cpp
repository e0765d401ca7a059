// Reading and writing sound files through libsndfile (include/dancecut/audio/audio_file.h).
#include "dancecut/audio/audio_file.h"

#include "dancecut/core/format.h"

#include <sndfile.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>

#include "dancecut/core/atomic_file.h"
#include "dancecut/core/input_file.h"

namespace dancecut {

double audio_clip::duration_s() const {
  return sample_rate_hz > 0.0 ? static_cast<double>(samples.size()) / sample_rate_hz : 0.0;
}

result<audio_clip> read_audio(const std::filesystem::path& path) {
  if (auto s = check_input_file(path, "a sound file (WAV, FLAC, OGG or MP3)"); !s)
    return std::move(s).take_error();
  SF_INFO info{};
  SNDFILE* raw = sf_open(path.c_str(), SFM_READ, &info);
  if (raw == nullptr) {
    return with_file(
        make_error(error_code::io, std::string("cannot read the sound file: ") + sf_strerror(nullptr) +
                                       " (expected WAV, FLAC, OGG or MP3 that libsndfile can decode)"),
        path.string());
  }
  const std::unique_ptr<SNDFILE, int (*)(SNDFILE*)> file(raw, sf_close);
  if (info.channels <= 0 || info.samplerate <= 0) {
    return with_file(make_error(error_code::value, "the sound file has " + std::to_string(info.channels) +
                                                       " channels at " + std::to_string(info.samplerate) +
                                                       " Hz; expected >= 1 channel at > 0 Hz"),
                     path.string());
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
        return with_file(make_error(error_code::value,
                                    "sample " + std::to_string(at) + " (at " +
                                        format_fixed(static_cast<double>(at) / info.samplerate, 3) +
                                        " s) is not a finite number (NaN or Inf); expected audio samples"),
                         path.string());
      }
      clip.samples.push_back(acc / static_cast<float>(ch));
    }
  }
  if (sf_error(file.get()) != SF_ERR_NO_ERROR) {
    return with_file(make_error(error_code::io, std::string("decoding failed: ") + sf_strerror(file.get())),
                     path.string());
  }
  if (clip.samples.empty()) {
    return with_file(make_error(error_code::value, "the sound file holds no samples; expected audio"),
                     path.string());
  }
  return clip;
}

namespace {

// A growing in-memory file for libsndfile's virtual I/O, so the finished WAV goes through the
// atomic writer like every other output.
struct memory_file {
  std::string bytes;
  sf_count_t at = 0;
};

sf_count_t mem_length(void* user) {
  return static_cast<sf_count_t>(static_cast<memory_file*>(user)->bytes.size());
}

sf_count_t mem_seek(sf_count_t offset, int whence, void* user) {
  auto* f = static_cast<memory_file*>(user);
  const sf_count_t base = whence == SEEK_SET   ? 0
                          : whence == SEEK_CUR ? f->at
                                               : static_cast<sf_count_t>(f->bytes.size());
  if (base + offset < 0) return -1;
  f->at = base + offset;
  return f->at;
}

sf_count_t mem_read(void* out, sf_count_t count, void* user) {
  auto* f = static_cast<memory_file*>(user);
  const auto size = static_cast<sf_count_t>(f->bytes.size());
  const sf_count_t n = std::max<sf_count_t>(0, std::min(count, size - f->at));
  if (n > 0) std::memcpy(out, f->bytes.data() + f->at, static_cast<std::size_t>(n));
  f->at += n;
  return n;
}

sf_count_t mem_write(const void* in, sf_count_t count, void* user) {
  auto* f = static_cast<memory_file*>(user);
  const auto end = static_cast<std::size_t>(f->at + count);
  if (end > f->bytes.size()) f->bytes.resize(end);
  std::memcpy(f->bytes.data() + f->at, in, static_cast<std::size_t>(count));
  f->at += count;
  return count;
}

sf_count_t mem_tell(void* user) { return static_cast<memory_file*>(user)->at; }

}  // namespace

status write_wav(const std::filesystem::path& path, const audio_clip& clip) {
  SF_INFO info{};
  info.samplerate = static_cast<int>(std::lround(clip.sample_rate_hz));
  info.channels = 1;
  info.format = SF_FORMAT_WAV | SF_FORMAT_PCM_16;
  memory_file memory;
  SF_VIRTUAL_IO io{mem_length, mem_seek, mem_read, mem_write, mem_tell};
  {
    SNDFILE* raw = sf_open_virtual(&io, SFM_WRITE, &info, &memory);
    if (raw == nullptr) {
      return with_file(
          make_error(error_code::io, std::string("cannot write the sound file: ") + sf_strerror(nullptr)),
          path.string());
    }
    const std::unique_ptr<SNDFILE, int (*)(SNDFILE*)> file(raw, sf_close);
    sf_command(file.get(), SFC_SET_CLIPPING, nullptr, SF_TRUE);
    const auto n = static_cast<sf_count_t>(clip.samples.size());
    if (sf_writef_float(file.get(), clip.samples.data(), n) != n) {
      return with_file(make_error(error_code::io, std::string("writing failed: ") + sf_strerror(file.get())),
                       path.string());
    }
  }  // sf_close writes the final header sizes
  return write_file_atomically(path, memory.bytes);
}

}  // namespace dancecut
