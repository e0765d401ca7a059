// Onset strength of audio: log-magnitude spectral flux on a kissfft STFT (Bello et al. 2005,
// "A tutorial on onset detection in music signals", IEEE TSAP 13(5); log compression as in
// Grosche & Mueller 2011), plus band energies per frame for beat-synchronous phrase features.
#pragma once

#include <cstddef>
#include <vector>

#include "dancecut/audio/audio_file.h"
#include "dancecut/tempo/novelty_envelope.h"

namespace dancecut {

struct onset_options {
  double window_s = 0.046;   // STFT window (Hann), seconds; rounded up to a power of two of samples
  double hop_s = 0.005;      // hop, seconds: 200 Hz envelope, 5 ms beat resolution before refinement
  double log_gamma = 100.0;  // log(1 + gamma |X|) compression
  double highpass_s = 0.4;   // local-mean removal window for the flux, seconds
  std::size_t num_bands = 8; // log-spaced bands (60 Hz - 8 kHz) for phrase features
  double low_band_hz = 400.0; // upper edge of the low band (kick and snare body) for the octave check
};

struct onset_analysis {
  novelty_envelope onset;        // "spectral_flux", unit standard deviation
  novelty_envelope low_onset;    // "low_band_flux": the same on the bins below low_band_hz
  std::vector<double> band_db;   // frames x num_bands, row-major, band energy in dB
  std::size_t num_bands = 0;
  std::vector<double> rms_db;    // per frame, signal level in dB full scale (silence detection)
};

// Computes the onset analysis of a clip. An empty clip gives empty outputs.
onset_analysis analyse_onsets(const audio_clip& clip, const onset_options& options = {});

}  // namespace dancecut
