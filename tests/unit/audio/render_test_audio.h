// Test songs the project makes itself: drum patterns and click tracks at known tempi, with swing,
// tempo drift, a silent intro and noise, plus the MIREX beat F-measure (+-70 ms).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <numbers>
#include <vector>

#include "dancecut/audio/audio_file.h"

namespace dancecut::testing {

struct test_song {
  double bpm_start = 120.0;     // tempo at the first beat
  double bpm_end = 120.0;       // tempo at the last beat (linear drift per beat)
  double duration_s = 20.0;     // total length including the intro
  double intro_s = 0.0;         // silence before the first beat
  double swing = 0.5;           // position of the off-beat eighth within the beat (0.5 straight, 0.667 swung)
  bool drums = true;            // kick/snare/hi-hat; false = click track (accented downbeat)
  int crash_every_beats = 0;    // a crash cymbal on every n-th beat from the first (0 = none)
  std::vector<int> crash_beats; // or on these beats
  double noise = 0.0;           // white noise amplitude (full scale 1)
  double sample_rate_hz = 22050.0;
  std::uint32_t seed = 1;
};

struct rendered_song {
  audio_clip clip;
  std::vector<double> beats_s;  // the true beat times
};

// A song at a constant tempo, `duration_s` long, the renderer's defaults otherwise.
inline test_song song(double bpm, double duration_s) {
  test_song s;
  s.bpm_start = s.bpm_end = bpm;
  s.duration_s = duration_s;
  return s;
}
// `s` with an intro, a swing, a drift to another tempo (when > 0), drums or clicks, and noise.
inline test_song with(test_song s, double intro_s, double swing, double drift_to, bool drums, double noise) {
  s.intro_s = intro_s;
  s.swing = swing;
  if (drift_to > 0.0) s.bpm_end = drift_to;
  s.drums = drums;
  s.noise = noise;
  return s;
}

inline rendered_song render_test_song(const test_song& s) {
  rendered_song out;
  out.clip.sample_rate_hz = s.sample_rate_hz;
  out.clip.source_channels = 1;
  out.clip.source = "<test song>";
  const auto n = static_cast<std::size_t>(s.duration_s * s.sample_rate_hz);
  out.clip.samples.assign(n, 0.0f);
  std::uint32_t state = s.seed * 2654435761u + 12345u;
  auto noise = [&state]() {
    state = state * 1664525u + 1013904223u;
    return static_cast<double>(state >> 8) / static_cast<double>(1u << 24) * 2.0 - 1.0;
  };
  std::vector<double> buf(n, 0.0);
  auto add_hit = [&](double t, int kind, double amp) {
    const auto start = static_cast<std::ptrdiff_t>(std::llround(t * s.sample_rate_hz));
    const double len_s = kind == 0 ? 0.15 : kind == 1 ? 0.12 : kind == 2 ? 0.04 : kind == 3 ? 0.02 : 0.6;
    const auto len = static_cast<std::ptrdiff_t>(len_s * s.sample_rate_hz);
    double phase = 0.0, prev_noise = 0.0;
    for (std::ptrdiff_t i = 0; i < len; ++i) {
      const std::ptrdiff_t j = start + i;
      if (j < 0 || j >= static_cast<std::ptrdiff_t>(n)) continue;
      const double tt = static_cast<double>(i) / s.sample_rate_hz;
      const double env = std::exp(-tt / (len_s / 4.0));
      double v = 0.0;
      if (kind == 0) {  // kick: 120 -> 50 Hz sweep
        phase += 2.0 * std::numbers::pi * (50.0 + 70.0 * std::exp(-tt / 0.03)) / s.sample_rate_hz;
        v = std::sin(phase);
      } else if (kind == 1) {  // snare: noise + 200 Hz tone
        v = 0.7 * noise() + 0.3 * std::sin(2.0 * std::numbers::pi * 200.0 * tt);
      } else if (kind == 2 || kind == 4) {  // hi-hat / crash: differenced noise
        const double w = noise();
        v = w - prev_noise;
        prev_noise = w;
      } else {  // click
        v = std::sin(2.0 * std::numbers::pi * 1000.0 * tt);
      }
      buf[static_cast<std::size_t>(j)] += amp * env * v;
    }
  };
  double t = s.intro_s;
  std::vector<double> beats;
  // Beats until the end; tempo drifts linearly with the beat index over the expected beat count.
  const double mean_bpm = 0.5 * (s.bpm_start + s.bpm_end);
  const double expected = (s.duration_s - s.intro_s) * mean_bpm / 60.0;
  for (int k = 0; t < s.duration_s - 0.05; ++k) {
    beats.push_back(t);
    const double frac = expected > 1.0 ? std::min(1.0, static_cast<double>(k) / (expected - 1.0)) : 0.0;
    t += 60.0 / (s.bpm_start + (s.bpm_end - s.bpm_start) * frac);
  }
  for (std::size_t k = 0; k < beats.size(); ++k) {
    const double next = k + 1 < beats.size() ? beats[k + 1] : beats[k] + (k > 0 ? beats[k] - beats[k - 1] : 0.5);
    const double off = beats[k] + s.swing * (next - beats[k]);
    if (s.drums) {
      add_hit(beats[k], k % 2 == 0 ? 0 : 1, k % 2 == 0 ? 0.8 : 0.5);
      add_hit(beats[k], 2, 0.25);
      add_hit(off, 2, 0.18);
    } else {
      add_hit(beats[k], 3, k % 4 == 0 ? 0.8 : 0.5);
    }
    if (s.crash_every_beats > 0 && k % static_cast<std::size_t>(s.crash_every_beats) == 0) add_hit(beats[k], 4, 0.35);
    if (std::find(s.crash_beats.begin(), s.crash_beats.end(), static_cast<int>(k)) != s.crash_beats.end()) {
      add_hit(beats[k], 4, 0.35);
    }
  }
  for (std::size_t i = 0; i < n; ++i) {
    double v = buf[i];
    if (s.noise > 0.0 && static_cast<double>(i) / s.sample_rate_hz >= s.intro_s) v += s.noise * noise();
    out.clip.samples[i] = static_cast<float>(std::clamp(v, -1.0, 1.0));
  }
  out.beats_s = std::move(beats);
  return out;
}

// MIREX beat F-measure: a detection matches an unmatched truth beat within +-window_s.
inline double beat_f_measure(const std::vector<double>& truth, const std::vector<double>& detected,
                             double window_s = 0.07) {
  if (truth.empty() && detected.empty()) return 1.0;
  if (truth.empty() || detected.empty()) return 0.0;
  std::vector<bool> used(truth.size(), false);
  std::size_t hits = 0;
  for (double d : detected) {
    std::size_t best = truth.size();
    double best_err = window_s;
    for (std::size_t i = 0; i < truth.size(); ++i) {
      const double err = std::abs(truth[i] - d);
      if (!used[i] && err <= best_err) {
        best_err = err;
        best = i;
      }
    }
    if (best < truth.size()) {
      used[best] = true;
      ++hits;
    }
  }
  const double p = static_cast<double>(hits) / static_cast<double>(detected.size());
  const double r = static_cast<double>(hits) / static_cast<double>(truth.size());
  return p + r > 0.0 ? 2.0 * p * r / (p + r) : 0.0;
}

}  // namespace dancecut::testing

namespace dancecut::testing {
// Least-squares tempo of the true beats.
inline double beats_bpm(const std::vector<double>& b) {
  const std::size_t n = b.size();
  if (n < 2) return 0.0;
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const auto x = static_cast<double>(i);
    sx += x; sy += b[i]; sxx += x * x; sxy += x * b[i];
  }
  const auto dn = static_cast<double>(n);
  return 60.0 / ((dn * sxy - sx * sy) / (dn * sxx - sx * sx));
}
}  // namespace dancecut::testing
