// Dynamic-programming beat tracking (Ellis 2007, "Beat tracking by dynamic programming",
// J. New Music Research 36(1) 51-60; the same recursion as librosa.beat.beat_track).
//
//   C(t) = O(t) + max_{tau} [ C(tau) - tightness * log((t - tau) / period)^2 ],  tau in [t - 2p, t - p/2]
//
// O is the novelty envelope scaled to unit standard deviation, the beats are backtracked from the
// best-scoring end, then each beat is refined to the sub-sample envelope peak within +-1/8 period
// and leading/trailing beats on silence are trimmed.
#pragma once

#include <cstddef>
#include <vector>

#include "dancecut/core/error.h"
#include "dancecut/tempo/novelty_envelope.h"

namespace dancecut {

struct beat_track_options {
  double tightness = 100.0;   // penalty weight of the log-interval deviation (librosa default)
  double begin_s = -1.0;      // track only from this time (< 0: the envelope's start)
  double end_s = -1.0;        // ... to this time (< 0: the envelope's end)
  bool trim = true;           // drop leading/trailing beats whose envelope is < trim_fraction of the median beat
  double trim_fraction = 0.2; // of the median beat's local envelope maximum
  double refine_fraction = 0.125;  // beats snap to the local envelope peak within this fraction of a period
};

struct beat_track {
  std::vector<double> times_s;   // increasing
  std::vector<double> strength;  // per beat: local envelope maximum / the envelope's 95th percentile, clamped to 1
  std::vector<double> envelope_at_beat;  // per beat: the local envelope maximum itself (unit-std envelope)
  double bpm = 0.0;              // 60 / the least-squares slope of beat time against beat index
  double score = 0.0;            // mean strength of the beats (0..1)
  double offbeat_ratio = 0.0;    // mean envelope at half-way points / mean at beats (x2 evidence)
  double parity_ratio = 1.0;     // mean envelope of the weaker of even/odd beats over the stronger's (x1/2 evidence)
  std::size_t strong_parity = 0; // 0 when the even beats are the stronger, 1 when the odd ones are
};

// Tracks beats at the tempo `bpm` through `e`. Returns no beats for an all-zero envelope or one
// shorter than two periods. Fails (error_code::value, naming it) when bpm is not a finite tempo
// > 0, the envelope's rate is not > 0 or tightness is negative.
result<beat_track> track_beats(const novelty_envelope& e, double bpm, const beat_track_options& options = {});

// Least-squares tempo (BPM) of a beat sequence: 60 / slope of time over index (0 for < 2 beats).
double fit_bpm(const std::vector<double>& times_s);

}  // namespace dancecut
