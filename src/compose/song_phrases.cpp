// Repeated phrases of a song (include/dancecut/compose/song_phrases.h).
#include "dancecut/compose/song_phrases.h"

#include <cmath>
#include <string>

#include "dancecut/audio/onset_strength.h"
#include "dancecut/core/time.h"

namespace dancecut {
namespace {

constexpr std::size_t k_phrase_beats = 8;

double correlation(std::span<const double> a, std::span<const double> b) {
  double ma = 0.0, mb = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) ma += a[i], mb += b[i];
  ma /= static_cast<double>(a.size());
  mb /= static_cast<double>(b.size());
  double sab = 0.0, saa = 0.0, sbb = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    sab += (a[i] - ma) * (b[i] - mb);
    saa += (a[i] - ma) * (a[i] - ma);
    sbb += (b[i] - mb) * (b[i] - mb);
  }
  return saa > 0.0 && sbb > 0.0 ? sab / std::sqrt(saa * sbb) : 0.0;
}

}  // namespace

status phrase_repeat_options::validate() const {
  if (std::isfinite(min_correlation) && min_correlation > 0.0 && min_correlation <= 1.0) return ok_status();
  return make_error(error_code::value,
                    "min_correlation must be in (0, 1], found " + std::to_string(min_correlation));
}

result<std::vector<int>> find_repeated_phrases(const audio_clip& song, std::span<const double> beats,
                                               std::size_t num_phrases, const phrase_repeat_options& o) {
  if (status s = o.validate(); !s) return std::move(s).take_error();
  if (beats.size() < k_phrase_beats * num_phrases + 1)
    return make_error(error_code::value, std::to_string(num_phrases) + " phrases need " +
                                             std::to_string(k_phrase_beats * num_phrases + 1) +
                                             " beats, found " + std::to_string(beats.size()));
  for (std::size_t i = 1; i < beats.size(); ++i)
    if (!(beats[i] > beats[i - 1])) return make_error(error_code::value, "the beat times are not increasing");
  const onset_analysis a = analyse_onsets(song);
  const std::size_t nb = a.num_bands, frames = a.onset.values.size();
  const std::size_t width = nb + 1;
  // Per beat: each band's mean dB and the mean onset strength over the beat's frames.
  const std::size_t num_beats = k_phrase_beats * num_phrases;
  std::vector<double> per_beat(num_beats * width, 0.0);
  for (std::size_t b = 0; b < num_beats; ++b) {
    const double dt = 1.0 / a.onset.rate_hz;
    const auto f0 = static_cast<std::size_t>(
        std::max<std::int64_t>(0, frame_at(beats[b] - a.onset.start_s, dt, rounding::nearest)));
    const auto f1 = static_cast<std::size_t>(
        std::max<std::int64_t>(0, frame_at(beats[b + 1] - a.onset.start_s, dt, rounding::nearest)));
    std::size_t n = 0;
    for (std::size_t f = f0; f < std::min(f1, frames); ++f, ++n) {
      for (std::size_t k = 0; k < nb; ++k) per_beat[b * width + k] += a.band_db[f * nb + k];
      per_beat[b * width + nb] += a.onset.values[f];
    }
    for (std::size_t k = 0; k < width && n > 0; ++k) per_beat[b * width + k] /= static_cast<double>(n);
  }
  // Each band's mean over the song removed, so the loudness of a band does not make every phrase alike.
  for (std::size_t k = 0; k < width; ++k) {
    double mean = 0.0;
    for (std::size_t b = 0; b < num_beats; ++b) mean += per_beat[b * width + k];
    mean /= static_cast<double>(num_beats);
    for (std::size_t b = 0; b < num_beats; ++b) per_beat[b * width + k] -= mean;
  }
  const std::size_t len = k_phrase_beats * width;
  std::vector<int> out(num_phrases, -1);
  for (std::size_t p = 1; p < num_phrases; ++p) {
    const std::span<const double> dp(per_beat.data() + p * len, len);
    for (std::size_t q = 0; q < p; ++q) {
      if (correlation(dp, std::span<const double>(per_beat.data() + q * len, len)) >= o.min_correlation) {
        out[p] = out[q] >= 0 ? out[q] : static_cast<int>(q);
        break;
      }
    }
  }
  return out;
}

}  // namespace dancecut
