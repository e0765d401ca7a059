// A novelty envelope: a non-negative signal sampled at a known rate whose peaks are candidate beat
// events (audio onsets, motion hits). The one input type of the tempo machinery.
#pragma once

#include <cstddef>
#include <span>
#include <string>
#include <vector>

namespace dancecut {

struct novelty_envelope {
  double rate_hz = 0.0;         // samples per second (> 0)
  double start_s = 0.0;         // time of values[0], seconds
  std::vector<double> values;   // >= 0 where events are, ~0 elsewhere
  std::string name;             // what it measures ("spectral_flux", "deceleration", ...)

  // Time in seconds of sample i (through time_at, core/time.h).
  double time_of(std::size_t i) const;
  // Duration covered, seconds ((n - 1) / rate; 0 for fewer than 2 samples).
  double duration_s() const;
};

// Linear-interpolation resampling of `e` to `rate_hz`, same start and end time.
novelty_envelope resample_envelope(const novelty_envelope& e, double rate_hz);

// Removes the local mean (a centred moving average of `window_s`), half-wave rectifies, and
// scales to unit standard deviation over the whole signal (a silent signal stays all zero).
// The usual post-processing of an onset-strength function (Bello et al. 2005, IEEE TSAP 13(5)).
void highpass_rectify_normalise(std::vector<double>& values, double rate_hz, double window_s);

// Weighted sum of envelopes that share rate and start (shorter ones are zero-padded).
novelty_envelope sum_envelopes(std::span<const novelty_envelope> parts, std::span<const double> weights,
                               std::string name);

}  // namespace dancecut
