// Log-magnitude spectral flux on a kissfft STFT (include/dancecut/audio/onset_strength.h).
#include "dancecut/audio/onset_strength.h"

#include <kissfft/kiss_fftr.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>

namespace dancecut {
namespace {
constexpr double k_onset_lag_windows = 0.25;  // flux peak lag behind the onset, in windows
}  // namespace

onset_analysis analyse_onsets(const audio_clip& clip, const onset_options& o) {
  onset_analysis out;
  out.num_bands = o.num_bands;
  const double sr = clip.sample_rate_hz;
  if (clip.samples.empty() || sr <= 0.0) return out;
  std::size_t nfft = 16;
  while (static_cast<double>(nfft) < o.window_s * sr) nfft *= 2;
  const auto hop = static_cast<std::size_t>(std::max(1.0, std::round(o.hop_s * sr)));
  const std::size_t len = clip.samples.size();
  const std::size_t frames = len / hop + 1;  // frame i is centred on sample i * hop
  const std::size_t bins = nfft / 2 + 1;

  const std::unique_ptr<std::remove_pointer_t<kiss_fftr_cfg>, void (*)(void*)> cfg(
      kiss_fftr_alloc(static_cast<int>(nfft), 0, nullptr, nullptr), kiss_fftr_free);
  std::vector<float> window(nfft), in(nfft);
  for (std::size_t i = 0; i < nfft; ++i) {
    window[i] = static_cast<float>(0.5 - 0.5 * std::cos(2.0 * std::numbers::pi * static_cast<double>(i) /
                                                        static_cast<double>(nfft)));
  }
  std::vector<kiss_fft_cpx> spec(bins);
  std::vector<double> prev(bins, 0.0), cur(bins, 0.0);
  // Log-spaced band edges 60 Hz .. min(8 kHz, Nyquist).
  std::vector<std::size_t> edges(o.num_bands + 1);
  const double f_lo = 60.0, f_hi = std::min(8000.0, 0.5 * sr);
  for (std::size_t b = 0; b <= o.num_bands; ++b) {
    const double f = f_lo * std::pow(f_hi / f_lo, static_cast<double>(b) / static_cast<double>(std::max<std::size_t>(1, o.num_bands)));
    edges[b] = std::min(bins - 1, static_cast<std::size_t>(std::round(f / sr * static_cast<double>(nfft))));
  }
  out.onset.rate_hz = sr / static_cast<double>(hop);
  // The flux of a Hann-windowed frame peaks when the onset is about a quarter window past its
  // centre... measured: see docs/tempo.md; frames are stamped with that lag removed.
  out.onset.start_s = k_onset_lag_windows * static_cast<double>(nfft) / sr;
  out.onset.name = "spectral_flux";
  out.onset.values.assign(frames, 0.0);
  out.low_onset = out.onset;
  out.low_onset.name = "low_band_flux";
  const auto low_bin = static_cast<std::size_t>(std::floor(o.low_band_hz / sr * static_cast<double>(nfft)));
  out.band_db.assign(frames * o.num_bands, 0.0);
  out.rms_db.assign(frames, -120.0);
  const std::ptrdiff_t half = static_cast<std::ptrdiff_t>(nfft / 2);
  for (std::size_t f = 0; f < frames; ++f) {
    const std::ptrdiff_t begin = static_cast<std::ptrdiff_t>(f * hop) - half;
    double energy = 0.0;
    for (std::size_t i = 0; i < nfft; ++i) {
      const std::ptrdiff_t j = begin + static_cast<std::ptrdiff_t>(i);
      const float x = (j >= 0 && j < static_cast<std::ptrdiff_t>(len)) ? clip.samples[static_cast<std::size_t>(j)] : 0.0f;
      energy += static_cast<double>(x) * static_cast<double>(x);
      in[i] = x * window[i];
    }
    out.rms_db[f] = 10.0 * std::log10(energy / static_cast<double>(nfft) + 1e-12);
    kiss_fftr(cfg.get(), in.data(), spec.data());
    double flux = 0.0, low_flux = 0.0;
    for (std::size_t k = 0; k < bins; ++k) {
      const double re = spec[k].r, im = spec[k].i;
      const double mag = std::sqrt(re * re + im * im);
      cur[k] = std::log1p(o.log_gamma * mag);
      const double d = std::max(0.0, cur[k] - prev[k]);  // frame -1 is silence
      flux += d;
      if (k <= low_bin) low_flux += d;
    }
    for (std::size_t b = 0; b < o.num_bands; ++b) {
      double e = 0.0;
      for (std::size_t k = edges[b]; k < std::max(edges[b] + 1, edges[b + 1]); ++k) {
        const double re = spec[k].r, im = spec[k].i;
        e += re * re + im * im;
      }
      out.band_db[f * o.num_bands + b] = 10.0 * std::log10(e + 1e-12);
    }
    out.onset.values[f] = flux;
    out.low_onset.values[f] = low_flux;
    std::swap(prev, cur);
  }
  highpass_rectify_normalise(out.onset.values, out.onset.rate_hz, o.highpass_s);
  highpass_rectify_normalise(out.low_onset.values, out.low_onset.rate_hz, o.highpass_s);
  return out;
}

}  // namespace dancecut
