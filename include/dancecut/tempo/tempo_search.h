// Global tempo search on a novelty envelope, with explicit half / double / two-thirds handling.
//
// Salience over a BPM grid is the product of a Fourier tempogram (peaks at the tempo and its
// multiples) and an autocorrelation tempogram (peaks at the tempo and its sub-multiples), so only
// the tempo itself is strong in both (Peeters 2007, "Template-based estimation of time-varying tempo",
// EURASIP J. Adv. Signal Process.; Grosche & Mueller 2011, IEEE TASLP 19(6)). A weak log-normal
// prior breaks ties. The winner is then compared explicitly with its x2, x1/2, x3/2 and x2/3
// relatives (the failures that count, issue 4), and the margin over the best relative is the
// tempo confidence.
#pragma once

#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "dancecut/core/error.h"
#include "dancecut/tempo/novelty_envelope.h"

namespace dancecut {

struct tempo_search_options {
  double min_bpm = 60.0;        // search range, BPM
  double max_bpm = 200.0;
  double step_bpm = 0.25;       // grid step, BPM (then refined by parabolic interpolation)
  double prior_bpm = 120.0;     // centre of the log-normal prior, BPM
  double prior_octaves = 1.0;   // its standard deviation in octaves (1 = weak)
  double window_s = 0.0;        // analysis span; 0 = the whole envelope
  // When best_max_bpm > 0, pick_tempo looks for the winner within [best_min_bpm, best_max_bpm]
  // only (its relatives anywhere in the grid): the motion's channel vote (channel_vote) chose
  // the tempo's neighbourhood.
  double best_min_bpm = 0.0;
  double best_max_bpm = 0.0;
};

// How a candidate tempo relates to the winner.
enum class tempo_relation {
  best,                        // the winner
  given,                       // the tempo was given (no search)
  x2,                          // twice the winner
  x1_2,                        // half the winner
  x3_2,                        // 3/2 of the winner
  x2_3,                        // 2/3 of the winner
  x2_rejected_by_parity,       // the search's winner, halved: every other beat was weaker
  x1_2_rejected_by_offbeats,   // the search's winner, doubled: the off-beats were as strong
};
// The relation as text: "best", "given", "x2", "x1/2", "x3/2", "x2/3", "x2 (rejected by parity)",
// "x1/2 (rejected by off-beats)".
std::string_view tempo_relation_name(tempo_relation r);

// A tempo the search considered, and how it relates to the winner.
struct tempo_candidate {
  double bpm = 0.0;
  double score = 0.0;       // salience x prior, 0..1 relative to the grid maximum
  tempo_relation relation = tempo_relation::best;
};

struct tempo_search_result {
  double bpm = 0.0;
  double confidence = 0.0;  // 0..1: periodicity strength x margin over the best relative
  double periodicity = 0.0; // normalised autocorrelation at the winning period, 0..1
  std::vector<tempo_candidate> candidates;  // best first
  std::vector<double> grid_bpm;             // the grid
  std::vector<double> salience;             // Fourier x ACF salience per grid BPM (before the prior)
};

// The log-normal tempo prior (unnormalised, 1 at prior_bpm): exp(-x^2 / 2) with x the distance
// from prior_bpm in octaves over prior_octaves (prior_octaves > 0).
double tempo_prior(double bpm, double prior_bpm, double prior_octaves);

// Salience per grid tempo of one envelope (unnormalised; for summing several envelopes).
std::vector<double> tempo_salience(const novelty_envelope& e, std::span<const double> grid_bpm);

// The BPM grid of `options` (min..max by step).
std::vector<double> tempo_grid(const tempo_search_options& options);

// Picks the tempo from a (possibly summed) salience over `grid_bpm`, with the prior and the
// relative checks. `periodicity` (0..1) is carried into the confidence.
tempo_search_result pick_tempo(std::span<const double> grid_bpm, std::span<const double> salience,
                               double periodicity, const tempo_search_options& options);

// The tempi a salience supports around a tempo: climbing the salience (no prior) from the grid
// point nearest `bpm` to its local maximum (parabolic refinement between grid points), and the
// contiguous range around that maximum where the salience stays at or above `fraction` (0..1) of
// it. A salience peak is as wide as its windows are short (8 s windows: about +-2 % at 160 BPM),
// so the range is where the envelope's periodicity cannot tell tempi apart, and a tempo outside
// it is one the signals do not support. `found` is false when the grid is empty, `bpm` lies
// outside it or the salience is 0 there.
struct tempo_support {
  bool found = false;
  double peak_bpm = 0.0;  // the local maximum, BPM
  double low_bpm = 0.0;   // the range, BPM (low_bpm <= peak_bpm <= high_bpm)
  double high_bpm = 0.0;
};
tempo_support supported_tempi(std::span<const double> grid_bpm, std::span<const double> salience, double bpm,
                              double fraction);

// The channels' vote for `bpm` (docs/tempo.md, "The channels vote with their peaks"): each
// channel i (salience saliences[i] over grid_bpm, weight weights[i]) votes where its salience is
// at least `fraction` (0..1) of its own maximum, at the grid point nearest `bpm` or nearest an
// octave of it (x1/2, x2; the octave is decided elsewhere), by weights[i] * (s / max - fraction) /
// (1 - fraction), its best of the three. A channel's broad, moderate salience adds nothing; a
// tempo where several channels peak collects their weights. 0 for an empty grid.
double channel_vote(std::span<const double> grid_bpm, std::span<const std::vector<double>> saliences,
                    std::span<const double> weights, double bpm, double fraction);

// Normalised autocorrelation (0..1, clamped) of `e` at the period of `bpm`, interpolated.
double periodicity_at(const novelty_envelope& e, double bpm);

}  // namespace dancecut
