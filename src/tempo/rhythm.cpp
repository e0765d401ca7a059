// Rhythm estimation entry points (include/dancecut/tempo/rhythm.h); algorithm in docs/tempo.md.
#include "dancecut/tempo/rhythm.h"

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numeric>
#include <optional>
#include <span>

#include "core/detail/lanes.h"
#include "dancecut/core/parallel.h"
#include "tempo/detail/lane_kernels.h"
#if DANCECUT_AVX2_KERNELS
#include <immintrin.h>
#endif

#include "dancecut/analysis/analysed_motion.h"
#include "dancecut/audio/audio_file.h"
#include "dancecut/audio/onset_strength.h"
#include "dancecut/core/format.h"
#include "dancecut/core/time.h"
#include "dancecut/features/signal.h"
#include "dancecut/tempo/beat_tracker.h"
#include "dancecut/tempo/motion_novelty.h"
#include "dancecut/tempo/onset_envelope.h"
#include "dancecut/tempo/tempo_search.h"

namespace dancecut {
namespace {

constexpr double k_motion_rate_hz = 100.0;      // motion envelopes are resampled to this rate (10 ms beats)
constexpr double k_count0_early_beats = 0.15;   // count 0 may be this many beats before the dance start
constexpr double k_min_analysis_s = 4.0;        // shortest signal (after the lead-in) analysed, seconds
constexpr double k_audio_silence_db = 30.0;     // music starts where the level rises within 30 dB of its 95th percentile
constexpr double k_audio_floor_dbfs = -60.0;    // ... and above -60 dBFS
constexpr double k_audio_phrase_decisive = 0.5; // audio phrase confidence from which the audio decides alone
constexpr double k_tempo_agree = 0.02;          // motion and audio tempi agree within 2 %
constexpr double k_phase_agree_s = 0.07;        // and their beats within the MIREX 70 ms window
constexpr double k_low_band_periodicity = 0.25; // low band periodic enough to decide the octave
constexpr double k_phrase_min_confidence = 0.3; // below this the phrase phase falls back to the prior (count 0 = count 1); random evidence reaches ~0.25 one time in 20
constexpr double k_half_parity_ratio = 0.5;     // every other beat below half the others' envelope: tempo x1/2
constexpr double k_double_offbeat_ratio = 0.8;  // off-beats at 80 % of the beats' envelope: tempo x2
constexpr double k_landing_window_beats = 0.125;  // a landing is "on" a beat (or half-beat) within 1/8 beat
constexpr std::size_t k_landing_min_count = 6;    // fewest landings on the strong beats for the feet octave check
constexpr double k_hip_parity_ratio = 0.25;       // ... and the hips' profile on the other beats < 25 % of theirs
constexpr double k_hip_alone_ratio = -0.1;        // or the hips alone: their profile on the other beats under its mean ...
constexpr double k_feet_agree_ratio = 0.35;       // ... and the feet agree (odd-beat landings <= 35 % of the even ones)
constexpr std::size_t k_half_step_min_count = 3;  // steps half a beat apart: at least this many ...
constexpr double k_half_step_fraction = 0.15;     // ... and this fraction of all steps: tempo x2,
// when at least this many of them come one after the other (four landings on successive half-beats):
// a synthetic unit stepping on every count of a fast dance read at half gives 4-5 in a row, the
// isolated quick steps of a slow composed dance 1 (docs/tempo.md, "The octave and the comb on
// composed dances").
constexpr std::size_t k_half_step_min_run = 3;
constexpr double k_support_fraction = 0.9;       // the tempi a salience supports: within 90 % of its peak
constexpr double k_octave_peak_tolerance = 0.03;  // an octave change moves to the salience's peak within 3 %
// The comb's peak over periods (comb_peak) is the largest value that is also the largest within
// this fraction of the tempo on either side (0.5 %: over a 64-beat dance a third of a beat of drift,
// a grid of its own; the spurious maxima a window's edge climbs to lie 2-4 % off, docs/tempo.md).
constexpr double k_comb_peak_reach = 0.005;
// A tempo one of the checks below overruled (an octave, the vote) keeps this share of its
// confidence: the estimate's own salience or grid said otherwise.
constexpr double k_overruled_confidence = 0.8;
constexpr double k_landing_parity_ratio = 0.15;   // landings on odd beats <= 15 % of those on even beats (>= 6): tempo x1/2
// The channels vote with their peaks (docs/tempo.md): a channel votes for a tempo where its
// salience is at least this fraction of its own maximum (the level of k_support_fraction) ...
constexpr double k_vote_fraction = k_support_fraction;
// ... among the summed salience's local maxima (prior included) at least this fraction of its best.
constexpr double k_vote_candidate_fraction = 0.5;
// Two candidates are one tempo family (the same or an octave apart) within this fraction: the
// summed salience's half-tempo peak is broad and lies up to 4.5 % off half the tempo's (64.00
// against 122.50 BPM on a composed dance); the nearest other relation, 5/4, is 25 % away.
constexpr double k_vote_family_tolerance = 0.06;
// Another family wins the vote with at least this many times the votes of the best's family:
// on the tuning dances the families the sum chose wrongly got >= 76 times fewer votes than the
// right ones, the one it chose rightly that another family outvoted 1.83 times (docs/tempo.md).
constexpr double k_vote_majority = 4.0;
// The speed minima and the Weight Effort agree on a tempo when their own tempi are within this
// fraction (or an octave): on the real takes that agree they are 0.2-3.7 % apart (Bandai 3.3 %,
// cmu 05_12 3.7 %); on composed dances 0.1-3.7 % where both sit on the target.
constexpr double k_whole_body_agree = 0.04;

std::string fmt(const char* f, double a) {
  char buf[160];
  std::snprintf(buf, sizeof buf, f, a);
  return buf;
}
std::string fmt2(const char* f, double a, double b) {
  char buf[200];
  std::snprintf(buf, sizeof buf, f, a, b);
  return buf;
}

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  const std::size_t k = v.size() / 2;
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
  return v[k];
}

tempo_search_options search_options(const rhythm_options& o) {
  tempo_search_options t;
  t.min_bpm = o.min_bpm;
  t.max_bpm = o.max_bpm;
  t.prior_bpm = o.prior_bpm;
  t.prior_octaves = o.prior_octaves;
  return t;
}

void add_common_parameters(rhythm_estimate& e, const rhythm_options& o) {
  e.parameters.emplace_back("min_bpm", o.min_bpm);
  e.parameters.emplace_back("max_bpm", o.max_bpm);
  e.parameters.emplace_back("prior_bpm", o.prior_bpm);
  e.parameters.emplace_back("prior_octaves", o.prior_octaves);
  e.parameters.emplace_back("tightness", o.tightness);
  e.parameters.emplace_back("count0_early_beats", k_count0_early_beats);
  e.parameters.emplace_back("shift_penalty_std", o.shift_penalty);
  e.parameters.emplace_back("phrase_min_confidence", k_phrase_min_confidence);
  e.parameters.emplace_back("half_parity_ratio", k_half_parity_ratio);
  e.parameters.emplace_back("double_offbeat_ratio", k_double_offbeat_ratio);
  e.parameters.emplace_back("landing_window_beats", k_landing_window_beats);
  e.parameters.emplace_back("landing_min_count", static_cast<double>(k_landing_min_count));
  e.parameters.emplace_back("landing_parity_ratio", k_landing_parity_ratio);
  e.parameters.emplace_back("hip_parity_ratio", k_hip_parity_ratio);
  e.parameters.emplace_back("half_step_min_count", static_cast<double>(k_half_step_min_count));
  e.parameters.emplace_back("half_step_fraction", k_half_step_fraction);
  e.parameters.emplace_back("half_step_min_run", static_cast<double>(k_half_step_min_run));
  e.parameters.emplace_back("hip_alone_ratio", k_hip_alone_ratio);
  e.parameters.emplace_back("feet_agree_ratio", k_feet_agree_ratio);
  e.parameters.emplace_back("support_fraction", k_support_fraction);
  e.parameters.emplace_back("octave_peak_tolerance", k_octave_peak_tolerance);
  e.parameters.emplace_back("comb_peak_reach", k_comb_peak_reach);
  e.parameters.emplace_back("audio_offset_s", o.audio_offset_s);
}

// Envelope restricted to [begin_s, end_s] (a copy).
novelty_envelope crop(const novelty_envelope& e, double begin_s, double end_s) {
  novelty_envelope out;
  out.rate_hz = e.rate_hz;
  out.name = e.name;
  const double dt = 1.0 / e.rate_hz;
  const std::int64_t n = static_cast<std::int64_t>(e.values.size());
  const std::int64_t a = std::clamp<std::int64_t>(frame_at(begin_s - e.start_s, dt, rounding::ceil), 0, n);
  const std::int64_t b = std::clamp<std::int64_t>(frame_at(end_s - e.start_s, dt, rounding::floor) + 1, a, n);
  out.start_s = e.time_of(static_cast<std::size_t>(a));
  out.values.assign(e.values.begin() + a, e.values.begin() + b);
  return out;
}

// The shared machinery on one (possibly summed) envelope: salience -> tempo -> DP beats.
struct machinery_result {
  tempo_search_result tempo;
  beat_track beats;
  std::vector<std::string> notes;
};

result<machinery_result> run_machinery(const novelty_envelope& env, std::span<const double> salience,
                                       std::span<const double> grid, double periodicity,
                                       const rhythm_options& o, const tempo_search_options& so,
                                       double track_from_s) {
  machinery_result r;
  if (o.known_bpm) {
    r.tempo.bpm = *o.known_bpm;
    r.tempo.confidence = 1.0;
    r.tempo.candidates.push_back({*o.known_bpm, 1.0, tempo_relation::given});
  } else {
    r.tempo = pick_tempo(grid, salience, periodicity, so);
  }
  beat_track_options bo;
  bo.tightness = o.tightness;
  bo.begin_s = track_from_s;
  result<beat_track> tracked = track_beats(env, r.tempo.bpm, bo);
  if (!tracked) return std::move(tracked).take_error();
  r.beats = std::move(*tracked);
  if (o.known_bpm) return r;
  // Explicit x1/2 and x2 checks on the tracked beats: every other beat clearly weaker means the
  // winner is a double of the tempo; off-beats as strong as the beats mean it is a half.
  const double half = r.tempo.bpm / 2.0, dbl = r.tempo.bpm * 2.0;
  std::string why;
  double chosen = 0.0;
  if (half >= o.min_bpm * 0.97 && r.beats.parity_ratio < k_half_parity_ratio) {
    chosen = half;
    why = fmt2("every other beat is weaker (parity ratio %.2f < %.2f): halved", r.beats.parity_ratio, k_half_parity_ratio);
  } else if (dbl <= o.max_bpm * 1.03 && r.beats.offbeat_ratio >= k_double_offbeat_ratio) {
    chosen = dbl;
    why = fmt2("off-beats as strong as beats (ratio %.2f >= %.2f): doubled", r.beats.offbeat_ratio, k_double_offbeat_ratio);
  }
  if (chosen > 0.0) {
    const double from = r.tempo.bpm;
    // The multiple of a tempo read at the other octave carries that octave's error (twice it,
    // doubling); the salience's own peak near it is where the signals put the new beat.
    const tempo_support near = supported_tempi(grid, salience, chosen, k_support_fraction);
    if (near.found && std::abs(near.peak_bpm / chosen - 1.0) <= k_octave_peak_tolerance) {
      why += fmt2(" (at the salience's peak near %.2f: %.2f BPM)", chosen, near.peak_bpm);
      chosen = near.peak_bpm;
    }
    result<beat_track> tracked_alt = track_beats(env, chosen, bo);
    if (!tracked_alt) return std::move(tracked_alt).take_error();
    beat_track& alt = *tracked_alt;
    if (alt.times_s.size() >= 4) {
      r.notes.push_back(fmt2("tempo %.2f -> %.2f BPM: ", from, chosen) + why);
      tempo_search_result t = r.tempo;
      t.bpm = chosen;
      for (tempo_candidate& c : t.candidates) {
        if (c.relation == tempo_relation::best)
          c.relation = chosen < from ? tempo_relation::x2_rejected_by_parity : tempo_relation::x1_2_rejected_by_offbeats;
      }
      t.candidates.insert(t.candidates.begin(), {chosen, t.candidates.empty() ? 0.0 : t.candidates.front().score, tempo_relation::best});
      t.confidence *= k_overruled_confidence;  // the grid disagreed with the beat-level check
      r.tempo = std::move(t);
      r.beats = std::move(alt);
    }
  } else {
    r.notes.push_back(fmt2("x1/2 check: parity ratio %.2f; x2 check: off-beat ratio %.2f (tempo kept)", r.beats.parity_ratio,
                           r.beats.offbeat_ratio));
  }
  return r;
}

// Foote novelty (Foote 2000, ICME "Automatic audio segmentation using a measure of audio novelty")
// on beat-synchronous feature vectors with a checkerboard kernel of half-width `half` beats,
// z-scored over the beats.
std::vector<double> beat_novelty(const std::vector<std::vector<double>>& feats, std::size_t half) {
  const std::size_t n = feats.size();
  std::vector<double> nov(n, 0.0);
  if (n < 2 * half + 1) return nov;
  auto dist = [&](std::size_t i, std::size_t j) {
    double s = 0.0;
    for (std::size_t d = 0; d < feats[i].size(); ++d) {
      const double x = feats[i][d] - feats[j][d];
      s += x * x;
    }
    return std::sqrt(s);
  };
  for (std::size_t k = 0; k < n; ++k) {
    double cross = 0.0, within = 0.0;
    std::size_t nc = 0, nw = 0;
    for (std::size_t a = k >= half ? k - half : 0; a < k; ++a) {
      for (std::size_t b = k; b < std::min(n, k + half); ++b) {
        cross += dist(a, b);
        ++nc;
      }
      for (std::size_t b = a + 1; b < k; ++b) {
        within += dist(a, b);
        ++nw;
      }
    }
    for (std::size_t a = k; a < std::min(n, k + half); ++a) {
      for (std::size_t b = a + 1; b < std::min(n, k + half); ++b) {
        within += dist(a, b);
        ++nw;
      }
    }
    if (nc > 0 && nw > 0) nov[k] = cross / static_cast<double>(nc) - within / static_cast<double>(nw);
  }
  return nov;
}

void zscore(std::vector<double>& v) {
  if (v.empty()) return;
  const double mean = std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
  double var = 0.0;
  for (double x : v) var += (x - mean) * (x - mean);
  const double sd = std::sqrt(var / static_cast<double>(v.size()));
  for (double& x : v) x = sd > 1e-12 ? (x - mean) / sd : 0.0;
}

struct phrase_result {
  std::size_t offset = 0;
  double confidence = 0.0;
  std::vector<std::size_t> starts;
  std::vector<phrase_shift> shifts;
};

// Viterbi over the count position (0..7, 0 = count 1) of each beat. A phrase start (position 0)
// earns the beat's z-scored boundary evidence; a 4-count phrase (position 3 -> 0) or a 12-count
// phrase (7 -> 4) costs `penalty`. `phase0_bonus` favours count 0 being count 1 (dances start on 1).
phrase_result phrase_viterbi(const std::vector<double>& ev, bool allow_shifts, double penalty, double phase0_bonus,
                             const std::vector<double>& times, std::size_t forced_offset = 8) {
  phrase_result out;
  const std::size_t n = ev.size();
  if (n == 0) return out;
  constexpr double neg = -std::numeric_limits<double>::infinity();
  auto run = [&](bool shifts, std::size_t forced_start, std::vector<std::array<int, 8>>* back_out,
                 std::array<double, 8>* final_out) {
    std::array<double, 8> score{};
    for (std::size_t s = 0; s < 8; ++s) {
      // Position of beat 0 is s: the first count 1 is at beat (8 - s) % 8.
      const std::size_t off = (8 - s) % 8;
      score[s] = (forced_start < 8 && off != forced_start) ? neg : (off == 0 ? phase0_bonus : 0.0);
      if (s == 0) score[s] += ev[0];
    }
    std::array<int, 8> none{};
    none.fill(-1);
    std::vector<std::array<int, 8>> back(n, none);
    for (std::size_t k = 1; k < n; ++k) {
      std::array<double, 8> next;
      next.fill(neg);
      std::array<int, 8> b{};
      b.fill(-1);
      for (int s = 0; s < 8; ++s) {
        if (score[static_cast<std::size_t>(s)] == neg) continue;
        auto relax = [&](int to, double cost) {
          const double v = score[static_cast<std::size_t>(s)] - cost;
          if (v > next[static_cast<std::size_t>(to)]) {
            next[static_cast<std::size_t>(to)] = v;
            b[static_cast<std::size_t>(to)] = s;
          }
        };
        relax((s + 1) % 8, 0.0);
        if (shifts && s == 3) relax(0, penalty);
        if (shifts && s == 7) relax(4, penalty);
      }
      next[0] += ev[k];
      score = next;
      back[k] = b;
    }
    if (back_out) *back_out = std::move(back);
    if (final_out) *final_out = score;
    return *std::max_element(score.begin(), score.end());
  };
  std::vector<std::array<int, 8>> back;
  std::array<double, 8> final_score{};
  const double best = run(allow_shifts, forced_offset, &back, &final_score);
  // Backtrack the positions.
  std::vector<int> pos(n, 0);
  int s = static_cast<int>(std::max_element(final_score.begin(), final_score.end()) - final_score.begin());
  for (std::size_t k = n; k-- > 0;) {
    pos[k] = s;
    if (k > 0) s = back[k][static_cast<std::size_t>(s)];
  }
  for (std::size_t k = 0; k < n; ++k) {
    if (pos[k] == 0) out.starts.push_back(k);
  }
  out.offset = out.starts.empty() ? 0 : out.starts.front() % 8;
  // Confidence: margin over the best path with any other initial phase, as a z statistic
  // (the difference of two phases' sums over P phrases has standard deviation ~ sqrt(2P)).
  // The phases are compared without shifts: with them, any phase can join the best path after
  // one penalty, which would cap the margin at about the penalty whatever the evidence.
  const double chosen = run(false, out.offset, nullptr, nullptr);
  double second = neg;
  for (std::size_t off = 0; off < 8; ++off) {
    if (off == out.offset) continue;
    second = std::max(second, run(false, off, nullptr, nullptr));
  }
  const double phrases = std::max(1.0, static_cast<double>(n) / 8.0);
  out.confidence = std::clamp((chosen - second) / (3.0 * std::sqrt(2.0 * phrases)), 0.0, 1.0);
  // Shifts: where consecutive phrase starts are not 8 beats apart.
  if (allow_shifts) {
    const double without = run(false, forced_offset, nullptr, nullptr);
    std::size_t count = 0;
    for (std::size_t i = 1; i < out.starts.size(); ++i) count += (out.starts[i] - out.starts[i - 1]) != 8 ? 1 : 0;
    for (std::size_t i = 1; i < out.starts.size(); ++i) {
      if (out.starts[i] - out.starts[i - 1] == 8) continue;
      phrase_shift ps;
      ps.beat_index = out.starts[i];
      ps.time_s = out.starts[i] < times.size() ? times[out.starts[i]] : 0.0;
      ps.confidence = std::clamp(std::tanh((best - without) / (2.0 * static_cast<double>(count))), 0.0, 1.0);
      out.shifts.push_back(ps);
    }
  }
  return out;
}

// Interpolated motion pose at time t (capture seconds).
std::vector<double> pose_at(const motion_signals& s, double t) {
  const double t0 = time_at(static_cast<std::int64_t>(s.first_frame), 1.0 / s.frame_rate_hz);
  const std::size_t n = s.body_speed_height_per_s.size();
  const double x = std::clamp((t - t0) * s.frame_rate_hz, 0.0, static_cast<double>(n - 1));
  const auto i0 = static_cast<std::size_t>(x);
  const std::size_t i1 = std::min(n - 1, i0 + 1);
  const double w = x - static_cast<double>(i0);
  std::vector<double> out(s.pose_dim);
  for (std::size_t d = 0; d < s.pose_dim; ++d) {
    out[d] = (1.0 - w) * s.pose[i0 * s.pose_dim + d] + w * s.pose[i1 * s.pose_dim + d];
  }
  return out;
}

// Per-beat phrase-boundary evidence from the motion: Foote novelty of the beat-synchronous pose
// (mean over the beat interval of root-relative effector positions) at 4- and 8-beat scales.
std::vector<double> motion_phrase_evidence(const motion_signals& s, const std::vector<double>& beats) {
  std::vector<std::vector<double>> feats;
  for (std::size_t k = 0; k < beats.size(); ++k) {
    const double next = k + 1 < beats.size() ? beats[k + 1] : beats[k] + (k > 0 ? beats[k] - beats[k - 1] : 0.5);
    std::vector<double> f(s.pose_dim, 0.0);
    constexpr int samples = 4;
    for (int q = 0; q < samples; ++q) {
      const std::vector<double> p = pose_at(s, beats[k] + (next - beats[k]) * (static_cast<double>(q) + 0.5) / samples);
      for (std::size_t d = 0; d < f.size(); ++d) f[d] += p[d] / samples;
    }
    feats.push_back(std::move(f));
  }
  std::vector<double> a = beat_novelty(feats, 4), b = beat_novelty(feats, 8);
  zscore(a);
  zscore(b);
  for (std::size_t k = 0; k < a.size(); ++k) a[k] = 0.5 * (a[k] + b[k]);
  zscore(a);
  return a;
}

// Per-beat phrase evidence from audio: Foote novelty of beat-synchronous band levels, the beat's
// onset strength (accents) and how much louder than its neighbours the beat is (crashes), z-scored.
std::vector<double> audio_phrase_evidence(const onset_analysis& a, const std::vector<double>& beats_song_s) {
  std::vector<std::vector<double>> feats;
  std::vector<double> accent;
  const double dt = 1.0 / a.onset.rate_hz;
  const auto nf = static_cast<std::int64_t>(a.onset.values.size());
  for (std::size_t k = 0; k < beats_song_s.size(); ++k) {
    const double next = k + 1 < beats_song_s.size() ? beats_song_s[k + 1] : beats_song_s[k] + 0.5;
    const std::int64_t f0 = std::clamp<std::int64_t>(frame_at(beats_song_s[k], dt), 0, nf - 1);
    const std::int64_t f1 = std::clamp<std::int64_t>(frame_at(next, dt), f0 + 1, nf);
    std::vector<double> f(a.num_bands, 0.0);
    for (std::int64_t i = f0; i < f1; ++i) {
      for (std::size_t b = 0; b < a.num_bands; ++b) {
        f[b] += a.band_db[static_cast<std::size_t>(i) * a.num_bands + b] / static_cast<double>(f1 - f0);
      }
    }
    feats.push_back(std::move(f));
    double m = 0.0;
    for (std::int64_t i = std::max<std::int64_t>(0, f0 - 3); i <= std::min(nf - 1, f0 + 3); ++i) {
      m = std::max(m, a.onset.values[static_cast<std::size_t>(i)]);
    }
    accent.push_back(m);
  }
  std::vector<double> nov = beat_novelty(feats, 4);
  // Single-beat salience: how far a beat's band levels stand from the median of its +-4 beats
  // (a crash or a stop on count 1 marks one beat, which the checkerboard kernel smears).
  std::vector<double> dev(feats.size(), 0.0);
  for (std::size_t k = 0; k < feats.size(); ++k) {
    const std::size_t lo = k >= 4 ? k - 4 : 0, hi = std::min(feats.size(), k + 5);
    double d2 = 0.0;
    for (std::size_t b = 0; b < a.num_bands; ++b) {
      std::vector<double> col;
      for (std::size_t i = lo; i < hi; ++i) col.push_back(feats[i][b]);
      const double x = feats[k][b] - median(col);
      d2 += x > 0.0 ? x * x : 0.0;  // louder than the neighbours, not quieter
    }
    dev[k] = std::sqrt(d2);
  }
  zscore(nov);
  zscore(accent);
  zscore(dev);
  for (std::size_t k = 0; k < nov.size(); ++k) nov[k] = 0.5 * (nov[k] + accent[k]) + dev[k];
  zscore(nov);
  return nov;
}

// The phrase grid from per-beat evidence; when the evidence does not pick a phase clearly
// (confidence < k_phrase_min_confidence), count 0 is taken as count 1 (dances start on 1) and only
// the 4-count shifts are searched.
phrase_result decide_phrase(const std::vector<double>& ev, const rhythm_options& o,
                            const std::vector<double>& times, estimate_origin& origin) {
  phrase_result p = phrase_viterbi(ev, o.detect_phrase_shifts, o.shift_penalty, 1.0, times);
  if (p.confidence < k_phrase_min_confidence && p.offset != 0) {
    const double c = p.confidence;
    p = phrase_viterbi(ev, o.detect_phrase_shifts, o.shift_penalty, 1.0, times, 0);
    p.confidence = c;
    origin = {c, estimate_source::prior,
              ": count 0 taken as count 1 (" + estimate_origin_text(origin) +
                  fmt(" evidence weak, confidence %.2f)", c)};
  }
  return p;
}

void apply_phrase(rhythm_estimate& e, const phrase_result& p, estimate_origin origin) {
  e.phrase_offset_beats = p.offset;
  e.phrase_start_beats = p.starts;
  e.shifts = p.shifts;
  origin.confidence = p.confidence;
  e.phrase_origin = std::move(origin);
}

void fill_tempo(rhythm_estimate& e, const machinery_result& r, estimate_source source,
                const std::string& detail, bool given) {
  e.bpm = r.beats.bpm > 0.0 && !given ? r.beats.bpm : r.tempo.bpm;
  e.bpm_origin = given ? estimate_origin{r.tempo.confidence, estimate_source::given, ""}
                       : estimate_origin{r.tempo.confidence, source, detail};
  e.tempo_candidates_bpm.clear();
  e.tempo_candidate_scores.clear();
  for (const tempo_candidate& c : r.tempo.candidates) {
    e.tempo_candidates_bpm.push_back(c.bpm);
    e.tempo_candidate_scores.push_back(c.score);
  }
  for (const std::string& n : r.notes) e.notes.push_back(n);
  for (const tempo_candidate& c : r.tempo.candidates) {
    if (c.relation == tempo_relation::best || c.relation == tempo_relation::given) continue;
    e.notes.push_back(fmt2("tempo %.2f BPM rejected: score %.3f", c.bpm, c.score) + " (" +
                      std::string(tempo_relation_name(c.relation)) + " of the winner)");
  }
}

// Beats from count 0 on (within [count0, end]).
// The earliest count 0 at beat period `period_s`: k_count0_early_beats before the dance start, or
// a quarter beat before a given count 0.
double earliest_count0_s(const std::optional<double>& known_count0_s, double dance_start_s, double period_s) {
  return known_count0_s ? *known_count0_s - 0.25 * period_s : dance_start_s - k_count0_early_beats * period_s;
}

void set_beats(rhythm_estimate& e, const beat_track& b, double count0_min_s, double end_s, double shift_s) {
  e.beat_times_s.clear();
  e.beat_strength.clear();
  for (std::size_t i = 0; i < b.times_s.size(); ++i) {
    const double t = b.times_s[i] - shift_s;
    if (t < count0_min_s || t > end_s) continue;
    e.beat_times_s.push_back(t);
    e.beat_strength.push_back(b.strength[i]);
  }
  e.count0_s = e.beat_times_s.empty() ? 0.0 : e.beat_times_s.front();
}

// Index of the element of the sorted, non-empty `v` nearest to `t` (ties to the earlier).
std::size_t nearest_index(const std::vector<double>& v, double t) {
  const auto it = std::lower_bound(v.begin(), v.end(), t);
  std::size_t j = static_cast<std::size_t>(it - v.begin());
  if (j >= v.size() || (j > 0 && t - v[j - 1] < v[j] - t)) j = j > 0 ? j - 1 : 0;
  return j;
}

// The estimate's beats become the grid a + k p within [from_s, end_s], each with the strength of
// the nearest of `ref` (beat times) in `ref_strength` (copies: they may be the estimate's own).
void grid_beats(rhythm_estimate& e, double a, double p, double from_s, double end_s, std::vector<double> ref,
                std::vector<double> ref_strength) {
  e.beat_times_s.clear();
  e.beat_strength.clear();
  for (double k = std::ceil((from_s - a) / p - 1e-9);; k += 1.0) {
    const double tk = a + k * p;
    if (tk > end_s) break;
    e.beat_times_s.push_back(tk);
    const std::size_t j = ref.empty() ? 0 : nearest_index(ref, tk);
    e.beat_strength.push_back(j < ref_strength.size() ? ref_strength[j] : 0.0);
  }
  e.bpm = 60.0 / p;
  e.count0_s = e.beat_times_s.empty() ? 0.0 : e.beat_times_s.front();
}

// Robust constant-tempo line t_k = a + k p through the tracked beats: three least-squares passes,
// each dropping the beats more than a quarter period off the last. Returns false when p <= 0.
bool robust_line(const std::vector<double>& t, double& a, double& p, std::vector<bool>& use) {
  use.assign(t.size(), true);
  a = t.front();
  p = (t.back() - t.front()) / static_cast<double>(t.size() - 1);
  for (int pass = 0; pass < 3; ++pass) {
    double sx = 0, sy = 0, sxx = 0, sxy = 0, cnt = 0;
    for (std::size_t i = 0; i < t.size(); ++i) {
      if (!use[i]) continue;
      const auto x = static_cast<double>(i);
      sx += x;
      sy += t[i];
      sxx += x * x;
      sxy += x * t[i];
      cnt += 1;
    }
    if (cnt < 4) break;
    p = (cnt * sxy - sx * sy) / (cnt * sxx - sx * sx);
    a = (sy - p * sx) / cnt;
    for (std::size_t i = 0; i < t.size(); ++i) use[i] = std::abs(t[i] - (a + p * static_cast<double>(i))) <= 0.25 * p;
  }
  return p > 0.0;
}

#if DANCECUT_AVX2_KERNELS
// The envelope's constants for comb_value_avx2.
struct comb_vectors {
  __m256d start, rate, zero, one, last;
};

// comb_search's value_at for four beat times: +0 outside the envelope, else the linear
// interpolation between the two samples around the time, read as one pair each (`pairs`: sample
// i and the next, the last repeated).
DANCECUT_AVX2_TARGET inline __m256d comb_value_avx2(const double* pairs, const comb_vectors& k, __m256d t) {
  const __m256d x = _mm256_mul_pd(_mm256_sub_pd(t, k.start), k.rate);
  const __m256d inside =
      _mm256_and_pd(_mm256_cmp_pd(x, k.zero, _CMP_GE_OQ), _mm256_cmp_pd(x, k.last, _CMP_LE_OQ));
  const __m256d xc = _mm256_min_pd(_mm256_max_pd(x, k.zero), k.last);  // outside lanes read a sample in range
  const __m128i i0 = _mm256_cvttpd_epi32(xc);
  const __m256d w = _mm256_sub_pd(xc, _mm256_cvtepi32_pd(i0));
  const __m128d p0 = _mm_loadu_pd(pairs + 2 * static_cast<std::size_t>(_mm_cvtsi128_si32(i0)));
  const __m128d p1 = _mm_loadu_pd(pairs + 2 * static_cast<std::size_t>(_mm_extract_epi32(i0, 1)));
  const __m128d p2 = _mm_loadu_pd(pairs + 2 * static_cast<std::size_t>(_mm_extract_epi32(i0, 2)));
  const __m128d p3 = _mm_loadu_pd(pairs + 2 * static_cast<std::size_t>(_mm_extract_epi32(i0, 3)));
  const __m256d a = _mm256_insertf128_pd(_mm256_castpd128_pd256(p0), p2, 1);  // p0 p0' p2 p2'
  const __m256d b = _mm256_insertf128_pd(_mm256_castpd128_pd256(p1), p3, 1);  // p1 p1' p3 p3'
  const __m256d y0 = _mm256_unpacklo_pd(a, b), y1 = _mm256_unpackhi_pd(a, b);
  const __m256d y = _mm256_add_pd(_mm256_mul_pd(_mm256_sub_pd(k.one, w), y0), _mm256_mul_pd(w, y1));
  return _mm256_and_pd(y, inside);
}

// comb_search's stretch where all eight lanes' beats are within end_s, four lanes a vector: each
// lane's beat time, interpolation and sum are comb_search's scalar operations (AVX2 without FMA,
// core/detail/lanes.h), the two samples read as one 16-byte pair. tk and acc are the lanes' beat times and
// sums, updated in place; returns the steps taken. Expects sm.size() < 2^31.
DANCECUT_AVX2_TARGET
std::size_t comb_common_avx2(const std::vector<double>& pairs, const novelty_envelope& env, double pp,
                             double end_s, double* tk, double* acc) {
  const double* const v = pairs.data();
  comb_vectors k;
  k.start = _mm256_set1_pd(env.start_s);
  k.rate = _mm256_set1_pd(env.rate_hz);
  k.zero = _mm256_setzero_pd();
  k.one = _mm256_set1_pd(1.0);
  k.last = _mm256_set1_pd(static_cast<double>(pairs.size() / 2 - 1));
  const __m256d step = _mm256_set1_pd(pp);
  __m256d t0 = _mm256_loadu_pd(tk), t1 = _mm256_loadu_pd(tk + 4);
  __m256d a0 = _mm256_loadu_pd(acc), a1 = _mm256_loadu_pd(acc + 4);
  std::size_t common = 0;
  double t_last = tk[7];  // lane 7's beat time, advanced by the same additions as in the vector
  while (t_last <= end_s) {
    a0 = _mm256_add_pd(a0, comb_value_avx2(v, k, t0));
    a1 = _mm256_add_pd(a1, comb_value_avx2(v, k, t1));
    t0 = _mm256_add_pd(t0, step);
    t1 = _mm256_add_pd(t1, step);
    t_last += pp;
    ++common;
  }
  _mm256_storeu_pd(tk, t0);
  _mm256_storeu_pd(tk + 4, t1);
  _mm256_storeu_pd(acc, a0);
  _mm256_storeu_pd(acc + 4, a1);
  return common;
}
#endif

}  // namespace

// The comb search over periods[begin, end): per period, every phase in 5 ms steps; the grid whose
// beats from from_s to end_s have the largest mean of `sm` (sampled linearly, rate and start of
// `env`). Eight phases at a time: each keeps its own sum in its own order (the same numbers as one
// phase at a time, compared in the same order), the eight dependency chains overlap in the CPU.
// The lanes' beat times grow with the lane (rounding is monotone), so while the last lane's beat
// is within end_s every lane's is: that stretch runs without a test per lane.
detail::comb_best detail::comb_search(const std::vector<double>& sm, const novelty_envelope& env,
                                      const std::vector<double>& periods, std::size_t begin, std::size_t end,
                                      double from_s, double end_s, std::vector<comb_best>* per_period) {
  if (per_period != nullptr) per_period->assign(end > begin ? end - begin : 0, comb_best{});
#if DANCECUT_AVX2_KERNELS
  const bool avx2 = detail::cpu_has_avx2() && sm.size() < (std::size_t{1} << 31);
  std::vector<double> pairs;  // sample i and sample i + 1 (the last repeated) side by side
  if (avx2) {
    pairs.resize(2 * sm.size());
    for (std::size_t i = 0; i < sm.size(); ++i) {
      pairs[2 * i] = sm[i];
      pairs[2 * i + 1] = sm[std::min(sm.size() - 1, i + 1)];
    }
  }
#endif
  const double last = static_cast<double>(sm.size() - 1);
  const double* const v = sm.data();
  auto value_at = [&](double time_s) {
    const double x = (time_s - env.start_s) * env.rate_hz;
    if (x < 0.0 || x > last) return 0.0;
    const auto i0 = static_cast<std::size_t>(x);
    const std::size_t i1 = std::min(sm.size() - 1, i0 + 1);
    const double w = x - static_cast<double>(i0);
    return (1.0 - w) * v[i0] + w * v[i1];
  };
  comb_best best;
  constexpr std::size_t k_lanes = 8;
  for (std::size_t q = begin; q < end; ++q) {
    const double pp = periods[q];
    double ph = 0.0;
    while (ph < pp) {
      double phs[k_lanes], tk[k_lanes], acc[k_lanes];
      std::size_t cnt[k_lanes], lanes = 0;
      for (; lanes < k_lanes && ph < pp; ++lanes, ph += 0.005) {
        phs[lanes] = ph;
        tk[lanes] = from_s + ph;
        acc[lanes] = 0.0;
        cnt[lanes] = 0;
      }
      if (lanes == k_lanes) {
        std::size_t common = 0;
#if DANCECUT_AVX2_KERNELS
        if (avx2) common = comb_common_avx2(pairs, env, pp, end_s, tk, acc);
#endif
        while (tk[k_lanes - 1] <= end_s) {
          for (std::size_t k = 0; k < k_lanes; ++k) {
            acc[k] += value_at(tk[k]);
            tk[k] += pp;
          }
          ++common;
        }
        for (std::size_t k = 0; k < k_lanes; ++k) cnt[k] = common;
      }
      for (std::size_t k = 0; k < lanes; ++k) {
        while (tk[k] <= end_s) {
          acc[k] += value_at(tk[k]);
          ++cnt[k];
          tk[k] += pp;
        }
      }
      for (std::size_t k = 0; k < lanes; ++k) {
        const double mean = cnt[k] > 0 ? acc[k] / static_cast<double>(cnt[k]) : 0.0;
        if (mean > best.value) best = {mean, pp, from_s + phs[k]};
        if (per_period != nullptr && mean > (*per_period)[q - begin].value)
          (*per_period)[q - begin] = {mean, pp, from_s + phs[k]};
      }
    }
  }
  return best;
}

std::size_t detail::comb_peak(const std::vector<double>& values, std::size_t reach) {
  const std::size_t n = values.size();
  if (n == 0) return 0;
  std::size_t top = 0;
  for (std::size_t q = 1; q < n; ++q)
    if (values[q] > values[top]) top = q;
  if (n < 2 * reach + 1) return top;
  std::size_t best = n;
  for (std::size_t q = reach; q + reach < n; ++q) {
    if (best < n && values[q] <= values[best]) continue;
    bool peak = true;
    for (std::size_t j = q - reach; j <= q + reach && peak; ++j) peak = values[j] <= values[q];
    if (peak) best = q;
  }
  return best < n ? best : top;
}

namespace {

using detail::comb_best;
using detail::comb_peak;
using detail::comb_search;

// Refines the line (a, p) to the grid (period within +-2 % in 0.02 BPM steps, any phase) that
// maximises the mean of the envelope (Gaussian-smoothed, sigma 50 ms) at its beats from from_s on.
// The comb's maximum over periods is jagged (grids a few per cent off still meet many hits at
// their best phase), so the periods stay within `support`, the tempi the envelope's salience
// supports (supported_tempi); when the line lies outside it, the +-2 % go around the salience's
// peak instead. The comb's maximum must be a peak of it (comb_peak, k_comb_peak_reach): at the
// window's edge it is checked past the edge (below). Long takes search the two halves of the
// periods on two threads; the halves' winners are compared in the order one search would meet
// them, so the result is the same.
struct comb_moved {  // the comb's maximum was not its peak (comb_peak): what was passed over
  bool moved = false;
  double max_bpm = 0.0, peak_bpm = 0.0, low_bpm = 0.0, high_bpm = 0.0;
};

comb_moved comb_refine(const novelty_envelope& env, double from_s, double end_s, const tempo_support& support,
                       double& a, double& p) {
  std::vector<double> sm(env.values.size());
  gaussian_smooth(env.values, 0.05 * env.rate_hz, sm);
  std::vector<double> periods;
  const double bpm0 = 60.0 / p;
  double lo = bpm0 * 0.98, hi = bpm0 * 1.02;
  if (support.found) {
    lo = std::max(std::min(bpm0, support.peak_bpm) * 0.98, support.low_bpm);
    hi = std::min(std::max(bpm0, support.peak_bpm) * 1.02, support.high_bpm);
  } else {
    lo = hi = bpm0;  // no salience near the tempo: nothing to move the period to, the phase only
  }
  for (double bpm = lo; bpm <= hi; bpm += 0.02) periods.push_back(60.0 / bpm);
  if (periods.empty()) return {};
  constexpr double k_thread_beats = 400.0;  // beats per comb from which a second thread pays
  const bool two = available_threads() > 1 && (end_s - from_s) / p >= k_thread_beats && periods.size() > 1;
  const std::size_t mid = two ? periods.size() / 2 : periods.size();
  comb_best half[2];
  std::vector<comb_best> per[2];
  parallel_for(two ? 2 : 1, [&](std::size_t i) {
    half[i] = i == 0 ? comb_search(sm, env, periods, 0, mid, from_s, end_s, &per[0])
                     : comb_search(sm, env, periods, mid, periods.size(), from_s, end_s, &per[1]);
  });
  comb_best best = half[0];
  if (two && half[1].value > best.value) best = half[1];
  if (best.value <= -1.0) return {};
  // The comb's maximum stands when it is a peak (the largest within the reach on either side).
  // Within the reach of the window's edge that cannot be told from the window alone: the comb is
  // searched twice the reach further beyond that edge. When its best peak there lies within the
  // window, the maximum was climbing towards a grid further off (past the reach beyond the edge)
  // and the window's own best peak is taken; when it lies just past the edge, the edge's maximum
  // is the shoulder of that peak and stands, as before.
  std::vector<comb_best> all = std::move(per[0]);
  all.insert(all.end(), per[1].begin(), per[1].end());
  const auto reach = static_cast<std::size_t>(std::lround(k_comb_peak_reach * bpm0 / 0.02));
  std::size_t top = 0;
  for (std::size_t q = 1; q < all.size(); ++q)
    if (all[q].value > all[top].value) top = q;
  const bool low_edge = top < reach, high_edge = top + reach >= all.size();
  if (!support.found || reach == 0 || (!low_edge && !high_edge)) {
    p = best.period;
    a = best.phase_s;
    return {};
  }
  std::vector<double> below, above;  // 0.02 BPM steps beyond each edge searched, outwards
  for (std::size_t j = 1; j <= 2 * reach; ++j) {
    if (low_edge && lo - 0.02 * static_cast<double>(j) > 0.0)
      below.push_back(60.0 / (lo - 0.02 * static_cast<double>(j)));
    if (high_edge) above.push_back(60.0 / (60.0 / periods.back() + 0.02 * static_cast<double>(j)));
  }
  std::vector<comb_best> ext_below, ext_above;
  if (!below.empty()) comb_search(sm, env, below, 0, below.size(), from_s, end_s, &ext_below);
  if (!above.empty()) comb_search(sm, env, above, 0, above.size(), from_s, end_s, &ext_above);
  std::vector<comb_best> line(ext_below.rbegin(), ext_below.rend());  // in rising BPM, as `all`
  line.insert(line.end(), all.begin(), all.end());
  line.insert(line.end(), ext_above.begin(), ext_above.end());
  std::vector<double> values(line.size());
  for (std::size_t q = 0; q < line.size(); ++q) values[q] = line[q].value;
  const std::size_t at = comb_peak(values, reach);
  const bool inside = at >= ext_below.size() && at < ext_below.size() + all.size();
  const comb_best& peak = inside ? line[at] : best;  // a peak just past the edge: the edge as before
  p = peak.period;
  a = peak.phase_s;
  if (peak.period == best.period) return {};
  return {true, 60.0 / best.period, 60.0 / peak.period, lo, 60.0 / periods.back()};
}

// The tracked beats become the constant-tempo grid through them (robust_line, then comb_refine),
// within [from_s, end_s].
// With a known tempo the period stays 60 / known_bpm and only the phase is fitted (the median
// of the tracked beats' offsets from the grid): given means given.
void regularise_beats(rhythm_estimate& e, const beat_track& b, const novelty_envelope& env, double from_s,
                      double end_s, const tempo_support& support,
                      std::optional<double> known_bpm = std::nullopt) {
  const std::vector<double>& t = b.times_s;
  if (t.size() < 4) return;
  std::vector<bool> use;
  double a = 0.0, p = 0.0;
  comb_moved moved;
  if (known_bpm) {
    p = 60.0 / *known_bpm;
    std::vector<double> offsets(t.size());
    for (std::size_t i = 0; i < t.size(); ++i) {
      const double d = t[i] - t.front() - p * static_cast<double>(i);
      offsets[i] = d - p * std::round(d / p);
    }
    a = t.front() + median(offsets);
    use.assign(t.size(), true);
  } else {
    if (!robust_line(t, a, p, use)) return;
    if (env.values.size() > 8) moved = comb_refine(env, from_s, end_s, support, a, p);
  }
  grid_beats(e, a, p, from_s, end_s, t, b.strength);
  std::size_t inliers = 0;
  for (bool u : use) inliers += u ? 1 : 0;
  e.notes.push_back(fmt2("motion beats regularised to a constant-tempo grid (%.0f of %.0f tracked beats within 1/4 beat)",
                         static_cast<double>(inliers), static_cast<double>(t.size())));
  if (moved.moved) {
    e.notes.push_back(
        fmt2("comb: its best grid in the searched %.2f-%.2f BPM, ", moved.low_bpm, moved.high_bpm) +
        fmt2("%.2f BPM, lies at the edge and is no peak of the comb searched past it: its peak at %.2f BPM "
             "taken",
             moved.max_bpm, moved.peak_bpm));
  }
}

// Replaces the beats by the grid a + k p within [from_s, end_s]; each new beat keeps the strength
// of the nearest old one.
void regrid(rhythm_estimate& e, double a, double p, double from_s, double end_s) {
  grid_beats(e, a, p, from_s, end_s, e.beat_times_s, e.beat_strength);
}

// The body's "down" (docs/tempo.md, "Feet and hips decide the beat's phase and octave"): the
// groove bottoms out on the count, while the arms accent the count, the "and" or anything between.
// A down profile over a cycle of `cycle` beats (period p, phase origin a) is the sum of the cues
// given, each as its relative modulation (value / mean - 1 per bin, so a flat cue adds nothing):
// folded envelopes and the toe landings' phase histogram, circularly smoothed by
// k_down_smooth_beats. Landings weigh by how many there are (full weight from k_down_full_landings).
constexpr std::size_t k_down_bins_per_beat = 32;  // phase resolution of the down profile, 1/32 beat
constexpr double k_down_smooth_beats = 1.0 / 32.0; // Gaussian smoothing of the profiles, beats (sigma)
constexpr double k_down_full_landings = 8.0;       // landings from which their histogram has full weight
constexpr double k_down_rephase_beats = 0.2;      // the grid moves to the down's phase when they differ by more
// The feet's down and the hips' are one when they peak within this of each other, beats: the
// synthetic dancer's (its feet land on the count) do on 455 of the sweeps' 480 dances; the
// composed Perfume dances' feet lead by more on 49 of 54, the trio's by 0.16-0.22 (docs/tempo.md).
constexpr double k_down_feet_agree_beats = 0.125;

struct down_profile {
  std::vector<double> total;  // per bin over the cycle
  std::size_t landings = 0;
};

void add_relative(std::vector<double>& total, const std::vector<double>& raw, double weight, double sigma_bins) {
  std::vector<double> profile(raw.size());
  gaussian_smooth_circular(raw, sigma_bins, profile);
  const double mean = std::accumulate(profile.begin(), profile.end(), 0.0) / static_cast<double>(profile.size());
  if (!(mean > 1e-12)) return;
  for (std::size_t i = 0; i < total.size(); ++i) total[i] += weight * (profile[i] / mean - 1.0);
}

std::size_t bin_of(double t, double a, double p, std::size_t bins, double cycle) {
  const double x = (t - a) / (p * cycle);
  const double frac = x - std::floor(x);
  return std::min(bins - 1, static_cast<std::size_t>(frac * static_cast<double>(bins)));
}

down_profile fold_down(std::span<const novelty_envelope* const> cues, const std::vector<double>& landings,
                       double a, double p, double cycle, double from_s, double end_s) {
  down_profile out;
  const auto bins = static_cast<std::size_t>(std::lround(cycle * static_cast<double>(k_down_bins_per_beat)));
  const double sigma = k_down_smooth_beats * static_cast<double>(k_down_bins_per_beat);
  out.total.assign(bins, 0.0);
  std::vector<double> hist(bins, 0.0);
  for (double t : landings) {
    if (t < from_s - 0.5 * p || t > end_s) continue;
    hist[bin_of(t, a, p, bins, cycle)] += 1.0;
    ++out.landings;
  }
  if (out.landings > 0) {
    add_relative(out.total, hist, std::min(1.0, static_cast<double>(out.landings) / k_down_full_landings), sigma);
  }
  for (const novelty_envelope* cue : cues) {
    const novelty_envelope& e = *cue;
    std::vector<double> acc(bins, 0.0), cnt(bins, 0.0);
    for (std::size_t i = 0; i < e.values.size(); ++i) {
      const double t = e.time_of(i);
      if (t < from_s || t > end_s) continue;
      const std::size_t b = bin_of(t, a, p, bins, cycle);
      acc[b] += e.values[i];
      cnt[b] += 1.0;
    }
    for (std::size_t b = 0; b < bins; ++b) acc[b] = cnt[b] > 0.0 ? acc[b] / cnt[b] : 0.0;
    add_relative(out.total, acc, 1.0, sigma);
  }
  return out;
}

struct motion_analysis {
  const motion_signals* signals_ = nullptr;  // the analysed motion's
  std::vector<std::string> notes;             // what the analysis decided, in order
  const motion_signals& signals() const { return *signals_; }
  novelty_envelope envelope;  // combined, at k_motion_rate_hz
  machinery_result machinery;
  double dance_start_s = 0.0;
  double dance_start_confidence = 0.0;
  std::vector<double> channel_weights;
  std::vector<novelty_envelope> parts;  // the channels at k_motion_rate_hz, from the dance start
  const novelty_envelope& part(motion_channel k) const {
    assert(parts.size() == k_motion_channel_count);
    return parts[static_cast<std::size_t>(k)];
  }
};

// The channels vote with their peaks (docs/tempo.md): the summed salience lets a tempo where
// every channel is moderately salient outscore one where two channels peak, and a channel whose
// salience is broad (the composed dances' toe landings) can carry it. Among the summed salience's
// local maxima within k_vote_candidate_fraction of its best (prior included), each gets its
// channel_vote (k_vote_fraction); a family (the same tempo or an octave, within
// k_vote_family_tolerance) has its best member's vote. When another family than the best's gets
// k_vote_majority times the best's family's vote, the returned options restrict the winner to the
// neighbourhood (k_octave_peak_tolerance) of that family's highest-scoring candidate (the octave
// is left to the summed salience and the checks that follow). Else `so` unchanged.
tempo_search_options vote_on_tempo(std::span<const double> grid, std::span<const double> total,
                                   std::span<const std::vector<double>> saliences,
                                   std::span<const double> weights, std::span<const double> own_bpm,
                                   const tempo_search_options& so, std::vector<std::string>& notes) {
  tempo_search_options out = so;
  // own_bpm is indexed by motion_channel below (the channels in their enum order).
  if (grid.size() < 3 || own_bpm.size() < k_motion_channel_count) return out;
  std::vector<double> score(grid.size());
  for (std::size_t g = 0; g < grid.size(); ++g)
    score[g] = total[g] * tempo_prior(grid[g], so.prior_bpm, so.prior_octaves);
  const auto b0 = static_cast<std::size_t>(std::max_element(score.begin(), score.end()) - score.begin());
  if (!(score[b0] > 0.0)) return out;
  std::vector<std::size_t> cands;
  for (std::size_t g = 1; g + 1 < grid.size(); ++g) {
    if (score[g] >= score[g - 1] && score[g] >= score[g + 1] &&
        score[g] >= k_vote_candidate_fraction * score[b0])
      cands.push_back(g);
  }
  // The summed salience's best is a candidate even at the grid's end (it is the reference the
  // others are weighed against).
  if (std::find(cands.begin(), cands.end(), b0) == cands.end()) cands.push_back(b0);
  std::stable_sort(cands.begin(), cands.end(),
                   [&](std::size_t x, std::size_t y) { return score[x] > score[y]; });
  if (cands.size() < 2) return out;
  auto same_family = [](double x, double y) {
    for (const double r : {1.0, 0.5, 2.0}) {
      if (std::abs(x / (r * y) - 1.0) <= k_vote_family_tolerance) return true;
    }
    return false;
  };
  const double t0 = grid[cands.front()];
  auto restrict_to = [&](std::size_t chosen, const std::string& why) {
    const double t = grid[chosen];
    out.best_min_bpm = t * (1.0 - k_octave_peak_tolerance);
    out.best_max_bpm = t * (1.0 + k_octave_peak_tolerance);
    notes.push_back(fmt2("tempo %.2f -> %.2f BPM: ", t0, t) + why);
  };
  // The whole body first: when the speed minima and the Weight Effort (both sums over the whole
  // body) agree on a tempo family, that family is the tempo's.
  const double spd = own_bpm[static_cast<std::size_t>(motion_channel::speed_minima)];
  const double we = own_bpm[static_cast<std::size_t>(motion_channel::weight_effort_minima)];
  auto of_whole_body = [&](double x) { return same_family(x, spd) || same_family(x, we); };
  if (std::abs(spd / we - 1.0) <= k_whole_body_agree ||
      std::abs(spd / (2.0 * we) - 1.0) <= k_whole_body_agree ||
      std::abs(we / (2.0 * spd) - 1.0) <= k_whole_body_agree) {
    if (of_whole_body(t0)) {
      notes.push_back(
          fmt2("whole-body cues agree (speed minima %.2f, Weight Effort %.2f BPM) with the best", spd, we));
      return out;
    }
    for (const std::size_t g : cands) {
      if (of_whole_body(grid[g])) {
        restrict_to(
            g, fmt2("the whole-body cues agree on its family (speed minima %.2f, Weight Effort %.2f BPM)",
                    spd, we));
        return out;
      }
    }
    notes.push_back(
        fmt2("whole-body cues agree (speed minima %.2f, Weight Effort %.2f BPM) on no candidate", spd, we));
    return out;
  }
  double best_family_vote = 0.0, other_vote = 0.0;
  std::size_t other = cands.front();
  std::string tally;
  for (const std::size_t g : cands) {
    const double v = channel_vote(grid, saliences, weights, grid[g], k_vote_fraction);
    tally += (tally.empty() ? "" : ", ") + fmt2("%.2f BPM %.3f", grid[g], v);
    if (same_family(grid[g], t0)) {
      best_family_vote = std::max(best_family_vote, v);
    } else if (v > other_vote) {
      other_vote = v;
      other = g;
    }
  }
  notes.push_back("channel vote (score >= " + fmt("%.2f of the best): ", k_vote_candidate_fraction) + tally);
  if (!(other_vote > 0.0 && other_vote >= k_vote_majority * best_family_vote)) return out;
  // The vote chose the tempo's family; its octave is the summed salience's (the highest-scoring
  // candidate of the family), then the checks that follow.
  for (const std::size_t g : cands) {
    if (same_family(grid[g], grid[other])) {
      restrict_to(g, fmt2("the channels' peaks agree on its family (vote %.3f against %.3f)", other_vote,
                          best_family_vote));
      break;
    }
  }
  return out;
}

result<motion_analysis> analyse_motion_rhythm(const analysed_motion& am, const rhythm_options& o) {
  motion_analysis a;
  a.signals_ = &*am.signals;
  std::vector<std::string>& notes = a.notes;
  for (const std::string& n : a.signals().notes) notes.push_back(n);
  a.dance_start_s = find_dance_start(a.signals(), o.still_displacement_height, a.dance_start_confidence);
  if (o.known_count0_s) a.dance_start_s = std::min(a.dance_start_s, *o.known_count0_s);
  const double end_s = am.duration_s;
  if (end_s - a.dance_start_s < k_min_analysis_s) {
    return with_file(make_error(error_code::value,
                                fmt2("the dance lasts %.2f s after its still lead-in (ends at %.2f s)", end_s - a.dance_start_s,
                                     a.dance_start_s) +
                                    fmt("; tempo estimation expects at least %.0f s", k_min_analysis_s)),
                     am.source);
  }
  const double from = std::max(0.0, a.dance_start_s - 0.5);
  const tempo_search_options so = search_options(o);
  const std::vector<double> grid = tempo_grid(so);
  // Each channel's own salience, tempo and periodicity, then their weighted sum in channel order.
  const std::vector<novelty_envelope>& channels = a.signals().channels;
  struct channel_tempo {
    novelty_envelope env;
    std::vector<double> salience;
    double bpm = 0.0, periodicity = 0.0;
  };
  std::vector<channel_tempo> per(channels.size());
  // Each channel's tempogram splits its grid over two threads on long takes (tempo_salience).
  for (std::size_t i = 0; i < channels.size(); ++i) {
    per[i].env = crop(resample_envelope(channels[i], k_motion_rate_hz), from, end_s);
    per[i].salience = tempo_salience(per[i].env, grid);
    per[i].bpm = pick_tempo(grid, per[i].salience, 0.0, so).bpm;
    per[i].periodicity = periodicity_at(per[i].env, per[i].bpm);
  }
  std::vector<novelty_envelope> parts;
  std::vector<double> total(grid.size(), 0.0);
  for (std::size_t i = 0; i < channels.size(); ++i) {
    const std::vector<double>& sal = per[i].salience;
    const double smax = *std::max_element(sal.begin(), sal.end());
    const double w = per[i].periodicity;
    a.channel_weights.push_back(w);
    notes.push_back(channels[i].name + fmt2(": own tempo %.2f BPM, periodicity %.3f", per[i].bpm, w));
    if (smax > 0.0) {
      for (std::size_t g = 0; g < grid.size(); ++g) total[g] += w * sal[g] / smax;
    }
    parts.push_back(std::move(per[i].env));
  }
  a.envelope = sum_envelopes(parts, a.channel_weights, "motion_novelty");
  a.parts = parts;
  std::vector<std::vector<double>> saliences;
  std::vector<double> own_bpm;
  for (const channel_tempo& c : per) {
    saliences.push_back(c.salience);
    own_bpm.push_back(c.bpm);
  }
  const tempo_search_options pick =
      o.known_bpm ? so : vote_on_tempo(grid, total, saliences, a.channel_weights, own_bpm, so, notes);
  tempo_search_result first = pick_tempo(grid, total, 0.0, pick);
  const double periodicity = periodicity_at(a.envelope, first.bpm);
  result<machinery_result> r = run_machinery(a.envelope, total, grid, periodicity, o, pick, from);
  if (!r) return with_file(std::move(r).take_error(), am.source);
  a.machinery = std::move(*r);
  if (pick.best_max_bpm > 0.0) a.machinery.tempo.confidence *= k_overruled_confidence;  // the summed salience said otherwise
  return a;
}

struct audio_analysis {
  onset_analysis onsets;
  machinery_result machinery;
  double music_start_s = 0.0;  // song time
  double duration_s = 0.0;
};

result<audio_analysis> analyse_audio(const audio_clip& clip, const rhythm_options& o,
                                     std::vector<std::string>& notes) {
  const std::string& song = clip.source;
  audio_analysis a;
  a.duration_s = clip.duration_s();
  a.onsets = analyse_onsets(clip);
  notes.push_back(fmt2("audio: %.0f Hz, %.2f s", clip.sample_rate_hz, a.duration_s) + ", " +
                  std::to_string(clip.source_channels) + " channel(s) mixed to mono");
  // Music start: the level rises within k_audio_silence_db of its 95th percentile.
  std::vector<double> lv = a.onsets.rms_db;
  std::vector<double> sorted = lv;
  std::sort(sorted.begin(), sorted.end());
  const double p95 = sorted.empty() ? -120.0 : sorted[static_cast<std::size_t>(0.95 * static_cast<double>(sorted.size() - 1))];
  const double threshold = std::max(k_audio_floor_dbfs, p95 - k_audio_silence_db);
  std::size_t start = lv.size();
  for (std::size_t i = 0; i < lv.size(); ++i) {
    if (lv[i] >= threshold) {
      start = i;
      break;
    }
  }
  if (start == lv.size()) {
    return with_file(
        make_error(error_code::value, fmt("the song is silent (95th-percentile level %.1f dBFS)", p95) +
                                          fmt("; expected music above %.0f dBFS", k_audio_floor_dbfs)),
        song);
  }
  a.music_start_s = a.onsets.onset.time_of(start);
  if (a.duration_s - a.music_start_s < k_min_analysis_s) {
    return with_file(make_error(error_code::value, fmt2("the song has %.2f s of music after %.2f s",
                                                        a.duration_s - a.music_start_s, a.music_start_s) +
                                                       fmt("; expected at least %.0f s", k_min_analysis_s)),
                     song);
  }
  const double from = std::max(0.0, a.music_start_s - 0.25);
  const novelty_envelope env = crop(a.onsets.onset, from, a.duration_s);
  const tempo_search_options so = search_options(o);
  const std::vector<double> grid = tempo_grid(so);
  std::vector<double> sal = tempo_salience(env, grid);
  const tempo_search_result first = pick_tempo(grid, sal, 0.0, so);
  double periodicity = periodicity_at(env, first.bpm);
  // Octave check on the low band (kick and snare body): when it is periodic on its own and its
  // tempo is x2 or x1/2 of the full band's, the low band's is taken (hi-hats make eighth notes look
  // like beats in the full band).
  const novelty_envelope low = crop(a.onsets.low_onset, from, a.duration_s);
  const std::vector<double> low_sal = tempo_salience(low, grid);
  const tempo_search_result low_pick = pick_tempo(grid, low_sal, 0.0, so);
  const double low_periodicity = periodicity_at(low, low_pick.bpm);
  const double ratio = low_pick.bpm / first.bpm;
  notes.push_back(fmt2("audio: full-band tempo %.2f BPM, low-band tempo %.2f BPM", first.bpm, low_pick.bpm) +
                  fmt(" (low-band periodicity %.2f)", low_periodicity));
  if (!o.known_bpm && low_periodicity >= k_low_band_periodicity &&
      (std::abs(ratio / 0.5 - 1.0) < 0.04 || std::abs(ratio / 2.0 - 1.0) < 0.04)) {
    notes.push_back(fmt2("tempo %.2f -> %.2f BPM: the low band (kick/snare) is periodic at the latter", first.bpm, low_pick.bpm));
    sal = low_sal;
    periodicity = low_periodicity;
  }
  result<machinery_result> r = run_machinery(a.onsets.onset, sal, grid, periodicity, o, so, from);
  if (!r) return with_file(std::move(r).take_error(), song);
  a.machinery = std::move(*r);
  return a;
}

// ---- The motion estimate as named stages over one context ------------------------------------
// analyse (analyse_motion_rhythm, above) -> track -> regularise -> down phase -> octave down ->
// octave up -> phrase. Each stage reads and updates the context's estimate.

struct motion_context {
  const analysed_motion& am;
  const motion_analysis& a;
  const rhythm_options& o;
  rhythm_estimate e;
  double count0_min = 0.0;  // earliest count 0, capture s
  double end_s = 0.0;       // the motion's end, capture s

  double period() const { return 60.0 / e.bpm; }
  // The earliest count 0 at the current tempo: k_count0_early_beats before the dance start (a
  // given count 0: a quarter beat before it). In beats of the tempo, so an octave change moves it.
  double count0_floor() const { return earliest_count0_s(o.known_count0_s, a.dance_start_s, period()); }
  // The grid's beats may be moved (no count 0 given) and the tempo changed (no tempo given).
  bool may_rephase() const { return !o.known_count0_s && e.beat_times_s.size() >= 8; }
  bool may_change_octave() const { return may_rephase() && !o.known_bpm; }
  // The tempi the motion's summed salience supports near `bpm` (tempo_search.h).
  tempo_support support_near(double bpm) const {
    return supported_tempi(a.machinery.tempo.grid_bpm, a.machinery.tempo.salience, bpm, k_support_fraction);
  }
};

// The dance start's parameters (find_dance_start): every estimate that reads the motion's start.
void add_dance_start_parameters(rhythm_estimate& e, const rhythm_options& o) {
  e.parameters.emplace_back("still_displacement_height", o.still_displacement_height);
  e.parameters.emplace_back("dance_start_sustain_s", k_dance_start_sustain_s);
  e.parameters.emplace_back("dance_start_sustain_fraction", k_dance_start_sustain_fraction);
  e.parameters.emplace_back("dance_start_moving_lead_ratio", k_dance_start_moving_lead_ratio);
}

void add_motion_parameters(motion_context& c) {
  rhythm_estimate& e = c.e;
  add_common_parameters(e, c.o);
  add_dance_start_parameters(e, c.o);
  e.parameters.emplace_back("motion_envelope_rate_hz", k_motion_rate_hz);
  e.parameters.emplace_back("toe_smooth_s", c.am.signal_options.toe_smooth_s);
  e.parameters.emplace_back("landing_max_height_leg", c.am.signal_options.landing_max_height_leg);
  e.parameters.emplace_back("down_smooth_beats", k_down_smooth_beats);
  e.parameters.emplace_back("down_full_landings", k_down_full_landings);
  e.parameters.emplace_back("down_rephase_beats", k_down_rephase_beats);
  e.parameters.emplace_back("down_feet_agree_beats", k_down_feet_agree_beats);
  e.parameters.emplace_back("vote_fraction", k_vote_fraction);
  e.parameters.emplace_back("vote_candidate_fraction", k_vote_candidate_fraction);
  e.parameters.emplace_back("vote_family_tolerance", k_vote_family_tolerance);
  e.parameters.emplace_back("vote_majority", k_vote_majority);
  e.parameters.emplace_back("whole_body_agree", k_whole_body_agree);
  e.parameters.emplace_back("overruled_confidence", k_overruled_confidence);
}

// Track: the machinery's tempo and beats from count 0 on.
status stage_track(motion_context& c) {
  rhythm_estimate& e = c.e;
  e.notes = c.a.notes;
  fill_tempo(e, c.a.machinery, estimate_source::motion, "", c.o.known_bpm.has_value());
  e.dance_start_s = c.a.dance_start_s;
  e.dance_start_origin = {c.a.dance_start_confidence, estimate_source::motion,
                          ": body speed leaves the still lead-in"};
  c.count0_min = c.count0_floor();
  set_beats(e, c.a.machinery.beats, c.count0_min, c.end_s, 0.0);
  if (e.beat_times_s.empty()) return make_error(error_code::value, "no beats were found in the motion after its lead-in");
  return ok_status();
}

// Regularise: motion hits scatter around the music's beats (+-50 ms on the Perfume takes); the
// music under a capture keeps its tempo, so the beats become the robust constant-tempo grid.
void stage_regularise(motion_context& c) {
  regularise_beats(c.e, c.a.machinery.beats, c.a.envelope, c.count0_min, c.end_s,
                   c.support_near(c.a.machinery.tempo.bpm), c.o.known_bpm);
}

// The peak of a one-beat down profile, in beats from its phase origin (-0.5..0.5).
double profile_peak_beats(const down_profile& d) {
  const auto best =
      static_cast<std::size_t>(std::max_element(d.total.begin(), d.total.end()) - d.total.begin());
  const double shift = (static_cast<double>(best) + 0.5) / static_cast<double>(d.total.size());
  return shift > 0.5 ? shift - 1.0 : shift;
}

// Down phase: motion hits come on the count, on the "and" and between (arm accents), but dancers
// land their steps and bottom out their groove on the count. The hips' profile (the folded
// hip-bounce envelope) and the feet's (the toe landings' histogram and the foot-landing envelope)
// are the down together when they peak within k_down_feet_agree_beats of each other (the down is
// then their summed profile's peak); else the hips' alone: the feet time the foot's arrival (the
// landing rule fires as the toe slows, the envelope at the impact), which on captured dancers
// comes 0.1-0.35 beat before the hips bottom out (docs/tempo.md, "Count 0 on composed dances").
// When the down peaks more than k_down_rephase_beats from the grid, the grid moves to it. `report`
// adds the check's note.
void stage_down_phase(motion_context& c, bool report) {
  rhythm_estimate& e = c.e;
  const double p = c.period(), a = e.beat_times_s.front();
  const std::vector<double>& landings = c.a.signals().landing_times_s;
  const novelty_envelope* const hips[] = {&c.a.part(motion_channel::hip_bounce)};
  const novelty_envelope* const feet[] = {&c.a.part(motion_channel::foot_landing)};
  const novelty_envelope* const both[] = {&c.a.part(motion_channel::foot_landing),
                                          &c.a.part(motion_channel::hip_bounce)};
  const down_profile h = fold_down(hips, {}, a, p, 1.0, c.a.dance_start_s, c.end_s);
  const double at_hips = profile_peak_beats(h);
  const down_profile f = fold_down(feet, landings, a, p, 1.0, c.a.dance_start_s, c.end_s);
  const double at_feet = profile_peak_beats(f);
  double apart = at_feet - at_hips;
  apart -= std::round(apart);
  // Hips that never bounce (a root held at one height: an in-place export) fold to a flat profile
  // whose peak is its first bin: the feet and hips together then decide, as before the hips led.
  const auto [h_lo, h_hi] = std::minmax_element(h.total.begin(), h.total.end());
  const bool hips_flat = h.total.empty() || *h_hi - *h_lo <= 1e-12;
  const bool agree = hips_flat || std::abs(apart) <= k_down_feet_agree_beats;
  const double shift =
      agree ? profile_peak_beats(fold_down(both, landings, a, p, 1.0, c.a.dance_start_s, c.end_s)) : at_hips;
  if (report) {
    e.notes.push_back(
        fmt2("down phase check: the hips bottom out %+.2f beat from the hits' grid, the feet land %+.2f",
             at_hips, at_feet) +
        fmt(" (%.0f toe landings): ", static_cast<double>(f.landings)) +
        (agree ? fmt("together %+.2f", shift)
               : fmt("the hips' (the feet more than %.3g beat off them)", k_down_feet_agree_beats)));
  }
  if (std::abs(shift) > k_down_rephase_beats) {
    regrid(e, a + shift * p, p, c.count0_min, c.end_s);
    e.notes.push_back(fmt("beats moved by %+.2f beat to the down's phase", shift));
  }
}

// The toe landings from half a beat before the dance start on.
std::vector<double> dance_landings(const motion_context& c) {
  std::vector<double> out;
  for (double t : c.a.signals().landing_times_s) {
    if (t >= c.a.dance_start_s - 0.5 * c.period()) out.push_back(t);
  }
  return out;
}

struct landing_parity {
  std::size_t even_odd[2] = {0, 0};  // landings on even / odd beats
  std::size_t on = 0, half = 0;      // on a beat, on a half-beat
  std::size_t strong = 0;            // the parity with more landings
};

landing_parity count_landing_parity(const motion_context& c) {
  landing_parity lp;
  const double p = c.period();
  for (double t : dance_landings(c)) {
    const double x = (t - c.e.beat_times_s.front()) / p;
    const double r = std::round(x);
    if (std::abs(x - r) <= k_landing_window_beats) {
      ++lp.on;
      if (r >= 0.0) ++lp.even_odd[static_cast<std::size_t>(r) % 2];
    } else if (std::abs(std::abs(x - r) - 0.5) <= k_landing_window_beats) {
      ++lp.half;
    }
  }
  lp.strong = lp.even_odd[1] > lp.even_odd[0] ? 1 : 0;
  return lp;
}

// The hips' profile over two beats on the feet's other beats over on their beats: the groove
// bottoms out on every count, so at the double of the tempo it has its low on one beat only.
double hip_parity_ratio(motion_context& c, std::size_t strong) {
  const novelty_envelope* const hips[] = {&c.a.part(motion_channel::hip_bounce)};
  const down_profile two = fold_down(hips, {}, c.e.beat_times_s.front(), c.period(), 2.0, c.a.dance_start_s, c.end_s);
  auto peak_near = [](const std::vector<double>& v, double at_beats) {
    const auto n = static_cast<std::ptrdiff_t>(v.size());
    const auto centre = static_cast<std::ptrdiff_t>(std::lround(at_beats * static_cast<double>(k_down_bins_per_beat)));
    const auto w = static_cast<std::ptrdiff_t>(k_down_bins_per_beat / 8);
    double mx = -1e9;
    for (std::ptrdiff_t k = centre - w; k <= centre + w; ++k) mx = std::max(mx, v[static_cast<std::size_t>(((k % n) + n) % n)]);
    return mx;
  };
  const double hs = peak_near(two.total, static_cast<double>(strong)), hw = peak_near(two.total, static_cast<double>(1 - strong));
  c.e.notes.push_back(fmt2("hips octave check: hip-bounce profile %.2f on the feet's beats, %.2f on the others", hs, hw));
  return hs > 1e-9 ? hw / hs : 1.0;
}

// Octave down: when the landings on the beats fall (nearly) all on every other beat, and the hips
// agree, the grid counts the "and"s too: keep the beats of the landings' parity, at half the tempo.
void stage_octave_down(motion_context& c) {
  rhythm_estimate& e = c.e;
  const landing_parity lp = count_landing_parity(c);
  const std::size_t strong = lp.strong;
  const double hip_ratio = hip_parity_ratio(c, strong);
  const double on_strong = static_cast<double>(lp.even_odd[strong]), on_other = static_cast<double>(lp.even_odd[1 - strong]);
  e.notes.push_back(fmt2("feet octave check: %.0f landings on even beats, %.0f on odd beats", static_cast<double>(lp.even_odd[0]),
                         static_cast<double>(lp.even_odd[1])) +
                    fmt2(", %.0f on the beats, %.0f on the half-beats", static_cast<double>(lp.on), static_cast<double>(lp.half)));
  // The tempo prior weighs in: the less likely half the tempo is than the tempo (65 vs 130 BPM:
  // 0.68 under the default log-normal), the lower the hips must be on the other beats.
  const double prior_ratio =
      std::min(1.0, tempo_prior(e.bpm / 2.0, c.o.prior_bpm, c.o.prior_octaves) / tempo_prior(e.bpm, c.o.prior_bpm, c.o.prior_octaves));
  const bool feet_decide = lp.even_odd[strong] >= k_landing_min_count && on_other <= k_landing_parity_ratio * on_strong &&
                           hip_ratio < k_hip_parity_ratio * prior_ratio;
  const bool hips_decide = hip_ratio < k_hip_alone_ratio && on_other <= k_feet_agree_ratio * on_strong;
  if (!(e.bpm / 2.0 >= c.o.min_bpm * 0.97 && (feet_decide || hips_decide))) return;
  std::vector<double> kept, kept_strength;
  for (std::size_t k = strong; k < e.beat_times_s.size(); k += 2) {
    kept.push_back(e.beat_times_s[k]);
    kept_strength.push_back(k < e.beat_strength.size() ? e.beat_strength[k] : 0.0);
  }
  e.notes.push_back(fmt2("tempo %.2f -> %.2f BPM: the feet land on every other beat only", e.bpm, e.bpm / 2.0));
  e.bpm /= 2.0;
  e.bpm_origin.confidence *= k_overruled_confidence;
  e.bpm_origin.detail += " (halved by the feet octave check)";
  e.tempo_candidates_bpm.insert(e.tempo_candidates_bpm.begin(), e.bpm);
  e.tempo_candidate_scores.insert(e.tempo_candidate_scores.begin(),
                                  e.tempo_candidate_scores.empty() ? 0.0 : e.tempo_candidate_scores.front());
  // Count 0 is the first beat from k_count0_early_beats before the dance start in beats of the new
  // tempo: the grid's beat before the first kept one may be it (it fell outside the margin of the
  // doubled tempo's shorter beat; a composed dance that starts moving on count 0 lost its count 0).
  c.count0_min = c.count0_floor();
  while (!kept.empty() && kept.front() - 60.0 / e.bpm >= c.count0_min) {
    kept.insert(kept.begin(), kept.front() - 60.0 / e.bpm);
    kept_strength.insert(kept_strength.begin(), kept_strength.front());
  }
  e.beat_times_s = std::move(kept);
  e.beat_strength = std::move(kept_strength);
  e.count0_s = e.beat_times_s.front();
}

// Octave up: steps half a beat apart, again and again, mean the grid counts every other beat (the
// beat is at least as fast as sustained stepping). Jumps land both feet at once and are not steps
// apart; a tempo that would leave the search range is not doubled.
void stage_octave_up(motion_context& c) {
  rhythm_estimate& e = c.e;
  if (e.bpm * 2.0 > c.o.max_bpm * 1.03) return;
  const double p = c.period();
  const std::vector<double> lands = dance_landings(c);
  std::size_t half_steps = 0, steps = 0, run = 0, longest = 0;
  for (std::size_t i = 1; i < lands.size(); ++i) {
    const double gap = (lands[i] - lands[i - 1]) / p;
    if (gap < k_landing_window_beats) continue;  // both feet together: a jump
    ++steps;
    if (std::abs(gap - 0.5) <= k_landing_window_beats) {
      ++half_steps;
      longest = std::max(longest, ++run);
    } else {
      run = 0;
    }
  }
  e.notes.push_back(fmt2("feet double check: %.0f of %.0f steps are half a beat apart",
                         static_cast<double>(half_steps), static_cast<double>(steps)) +
                    fmt(", at most %.0f in a row", static_cast<double>(longest)));
  if (half_steps < k_half_step_min_count || static_cast<double>(half_steps) < k_half_step_fraction * static_cast<double>(steps)) return;
  // Sustained: steps half a beat apart again and again, not a quick step here and there (a slow
  // dance's grace steps, each between longer gaps, read at twice its tempo otherwise).
  if (longest < k_half_step_min_run) {
    e.notes.push_back(fmt("tempo kept: the steps half a beat apart never come %.0f in a row",
                          static_cast<double>(k_half_step_min_run)));
    return;
  }
  // Some salience must peak near the double (within k_octave_peak_tolerance, as for the envelope's
  // octave change): climbing from 2T can reach a peak far off it (a composed dance at 100 BPM
  // climbed from 199.9 to 167, and the refined period followed it there).
  const tempo_support dbl = c.support_near(2.0 * e.bpm);
  if (!dbl.found || std::abs(dbl.peak_bpm / (2.0 * e.bpm) - 1.0) > k_octave_peak_tolerance) {
    e.notes.push_back(fmt("tempo kept: no channel's salience supports %.2f BPM", 2.0 * e.bpm) +
                      (dbl.found ? fmt(" (the nearest peak is at %.2f BPM)", dbl.peak_bpm) : std::string()));
    return;
  }
  e.notes.push_back(fmt2("tempo %.2f -> %.2f BPM: the feet step half a beat apart", e.bpm, e.bpm * 2.0));
  // Count 0's margin in beats of the doubled tempo (as after the feet halve it).
  c.count0_min = earliest_count0_s(c.o.known_count0_s, c.a.dance_start_s, 0.5 * p);
  regrid(e, e.beat_times_s.front(), 0.5 * p, c.count0_min, c.end_s);
  // The period came from the hits' grid at half the tempo, where half as many beats fixed it:
  // refine it on the new beat with the same comb search (+-2 %) the hits' grid had.
  beat_track doubled;
  doubled.times_s = e.beat_times_s;
  doubled.strength = e.beat_strength;
  regularise_beats(e, doubled, c.a.envelope, c.count0_min, c.end_s, c.support_near(e.bpm));
  e.notes.push_back(fmt("period refined on the doubled beat: %.2f BPM", e.bpm));
  stage_down_phase(c, false);  // the down's phase again, on the new beat (it was measured on beats twice as long)
  e.bpm_origin.confidence *= k_overruled_confidence;
  e.bpm_origin.detail += " (doubled by the feet)";
}

// Phrase: count 0's confidence, then the 8-count phase and its 4-count shifts from the pose novelty.
void stage_phrase(motion_context& c) {
  rhythm_estimate& e = c.e;
  double mean_strength = 0.0;
  for (std::size_t i = 0; i < std::min<std::size_t>(4, e.beat_strength.size()); ++i) mean_strength += e.beat_strength[i] / 4.0;
  e.count0_origin = {
      c.o.known_count0_s ? 1.0 : std::clamp(c.a.dance_start_confidence * (0.5 + mean_strength), 0.0, 1.0),
      c.o.known_count0_s ? estimate_source::given : estimate_source::motion,
      c.o.known_count0_s ? "" : ": first tracked beat after the dance start"};
  const std::vector<double> ev = motion_phrase_evidence(c.a.signals(), e.beat_times_s);
  estimate_origin src{0.0, estimate_source::motion,
                      ": pose novelty at 4- and 8-beat scales, count 0 favoured as count 1"};
  const phrase_result p = decide_phrase(ev, c.o, e.beat_times_s, src);
  apply_phrase(e, p, src);
}

result<rhythm_estimate> estimate_from_motion(const analysed_motion& am, const motion_analysis& a, const rhythm_options& o) {
  motion_context c{am, a, o, {}, 0.0, am.duration_s};
  add_motion_parameters(c);
  if (status s = stage_track(c); !s) return s.error();
  stage_regularise(c);
  if (c.may_rephase()) stage_down_phase(c, true);
  if (c.may_change_octave()) stage_octave_down(c);
  if (c.may_change_octave()) stage_octave_up(c);
  stage_phrase(c);
  return std::move(c.e);
}

result<rhythm_estimate> no_signals(const analysed_motion& am) {
  return with_file(make_error(error_code::usage, "the motion was analysed without the tempo's motion signals "
                                                 "(analysis_options::want_tempo_signals); the tempo cannot be estimated"),
                   am.source);
}

}  // namespace

status rhythm_options::validate() const {
  auto bad = [](const std::string& what, double v, const std::string& expected) -> status {
    return make_error(error_code::value, "rhythm option " + what + " = " + format_number(v) + ": expected " + expected);
  };
  if (!(min_bpm > 0.0) || !std::isfinite(min_bpm)) return bad("min_bpm", min_bpm, "a tempo > 0 BPM");
  if (!(max_bpm > min_bpm) || !std::isfinite(max_bpm)) return bad("max_bpm", max_bpm, "a tempo > min_bpm (" + format_number(min_bpm) + " BPM)");
  if (!(prior_bpm > 0.0) || !std::isfinite(prior_bpm)) return bad("prior_bpm", prior_bpm, "a tempo > 0 BPM");
  if (!(prior_octaves > 0.0) || !std::isfinite(prior_octaves)) return bad("prior_octaves", prior_octaves, "a width > 0 octaves");
  if (!(tightness >= 0.0) || !std::isfinite(tightness)) return bad("tightness", tightness, "a weight >= 0");
  if (known_bpm && !(*known_bpm > 0.0 && *known_bpm <= 1000.0)) return bad("known_bpm", *known_bpm, "a tempo in (0, 1000] BPM");
  if (known_count0_s && !(*known_count0_s >= 0.0 && std::isfinite(*known_count0_s)))
    return bad("known_count0_s", *known_count0_s, "a time >= 0 s");
  if (!(still_displacement_height > 0.0) || !std::isfinite(still_displacement_height))
    return bad("still_displacement_height", still_displacement_height, "> 0 body heights");
  if (!(shift_penalty >= 0.0) || !std::isfinite(shift_penalty)) return bad("shift_penalty", shift_penalty, ">= 0 novelty std");
  if (!std::isfinite(audio_offset_s)) return bad("audio_offset_s", audio_offset_s, "a finite time in seconds");
  return ok_status();
}

result<rhythm_estimate> estimate_rhythm(const analysed_motion& am, const rhythm_options& o) {
  if (auto s = o.validate(); !s) return s.error();
  if (!am.signals) return no_signals(am);
  result<motion_analysis> ma = analyse_motion_rhythm(am, o);
  if (!ma) return std::move(ma).take_error();
  return estimate_from_motion(am, *ma, o);
}

result<rhythm_estimate> estimate_rhythm(const motion& m, const rhythm_options& o) {
  if (auto s = o.validate(); !s) return s.error();
  analysis_options ao;
  ao.want_features = false;
  result<analysed_motion> am = analyse_motion(m, ao, o.mapping);
  if (!am) return std::move(am).take_error();
  return estimate_rhythm(*am, o);
}

result<rhythm_estimate> estimate_rhythm_from_audio(const std::filesystem::path& song, const rhythm_options& o) {
  if (auto s = o.validate(); !s) return s.error();
  result<audio_clip> clip = read_audio(song);
  if (!clip) return std::move(clip).take_error();
  return estimate_rhythm_from_audio(*clip, o);
}

result<rhythm_estimate> estimate_rhythm_from_audio(const audio_clip& song, const rhythm_options& o) {
  if (auto s = o.validate(); !s) return s.error();
  rhythm_estimate e;
  add_common_parameters(e, o);
  e.parameters.emplace_back("audio_silence_db", k_audio_silence_db);
  e.parameters.emplace_back("audio_floor_dbfs", k_audio_floor_dbfs);
  e.parameters.emplace_back("low_band_periodicity", k_low_band_periodicity);
  result<audio_analysis> aa = analyse_audio(song, o, e.notes);
  if (!aa) return std::move(aa).take_error();
  const audio_analysis& a = *aa;
  fill_tempo(e, a.machinery, estimate_source::audio, "", o.known_bpm.has_value());
  e.dance_start_s = a.music_start_s - o.audio_offset_s;
  e.dance_start_origin = {0.5, estimate_source::audio, ": the music starts (no motion given)"};
  const double period = 60.0 / e.bpm;
  set_beats(e, a.machinery.beats, e.dance_start_s - k_count0_early_beats * period, a.duration_s, o.audio_offset_s);
  if (e.beat_times_s.empty()) return make_error(error_code::value, "no beats were found in the song");
  e.count0_origin = {0.5, estimate_source::audio, ": first beat after the music starts"};
  std::vector<double> song_beats;
  for (double t : e.beat_times_s) song_beats.push_back(t + o.audio_offset_s);
  const std::vector<double> ev = audio_phrase_evidence(a.onsets, song_beats);
  estimate_origin src{0.0, estimate_source::audio, ": band-level novelty and beat accents"};
  const phrase_result p = decide_phrase(ev, o, e.beat_times_s, src);
  apply_phrase(e, p, src);
  return e;
}

result<rhythm_estimate> estimate_rhythm_combined(const motion& m, const std::filesystem::path& song,
                                                 const rhythm_options& o) {
  if (auto s = o.validate(); !s) return s.error();
  analysis_options ao;
  ao.want_features = false;
  result<analysed_motion> am = analyse_motion(m, ao, o.mapping);
  if (!am) return std::move(am).take_error();
  return estimate_rhythm_combined(*am, song, o);
}

result<rhythm_estimate> estimate_rhythm_combined(const analysed_motion& am, const std::filesystem::path& song,
                                                 const rhythm_options& o) {
  if (auto s = o.validate(); !s) return s.error();
  if (!am.signals) return no_signals(am);
  rhythm_estimate e;
  add_common_parameters(e, o);
  add_dance_start_parameters(e, o);  // the motion's dance start is the estimate's
  e.parameters.emplace_back("audio_phrase_decisive", k_audio_phrase_decisive);
  e.parameters.emplace_back("tempo_agree_fraction", k_tempo_agree);
  e.parameters.emplace_back("phase_agree_s", k_phase_agree_s);
  result<motion_analysis> ma = analyse_motion_rhythm(am, o);
  if (!ma) return std::move(ma).take_error();
  e.notes = ma->notes;
  result<audio_clip> clip = read_audio(song);
  if (!clip) return std::move(clip).take_error();
  result<audio_analysis> aa = analyse_audio(*clip, o, e.notes);
  if (!aa) return std::move(aa).take_error();
  const motion_analysis& mo = *ma;
  const audio_analysis& au = *aa;
  fill_tempo(e, au.machinery, estimate_source::audio, " (beats win on timing)", o.known_bpm.has_value());
  e.dance_start_s = mo.dance_start_s;
  e.dance_start_origin = {mo.dance_start_confidence, estimate_source::motion,
                          ": body speed leaves the still lead-in"};
  const double period = 60.0 / e.bpm;
  set_beats(e, au.machinery.beats, earliest_count0_s(o.known_count0_s, mo.dance_start_s, period), am.duration_s,
            o.audio_offset_s);
  if (e.beat_times_s.empty()) return make_error(error_code::value, "no audio beats fall within the capture after its lead-in");
  e.count0_origin = {mo.dance_start_confidence, estimate_source::audio,
                     " beat nearest after the motion's dance start"};

  // Sync check: the motion's own beats against the audio's (capture time).
  audio_sync& sy = e.sync;
  sy.checked = true;
  sy.given_offset_s = o.audio_offset_s;
  // The motion's own estimate, with its feet phase and octave checks (the raw motion hits come on
  // the "and" as often as on the count).
  // Without a given count 0 the motion's own analysis is the one made above.
  rhythm_options motion_only = o;
  motion_only.known_count0_s.reset();
  result<motion_analysis> own_analysis = o.known_count0_s ? analyse_motion_rhythm(am, motion_only) : result<motion_analysis>(mo);
  if (!own_analysis) return std::move(own_analysis).take_error();
  result<rhythm_estimate> own = estimate_from_motion(am, *own_analysis, motion_only);
  if (!own) return std::move(own).take_error();
  sy.motion_bpm = own->bpm;
  sy.audio_bpm = e.bpm;
  sy.tempo_agrees = std::abs(sy.motion_bpm / sy.audio_bpm - 1.0) <= k_tempo_agree;
  std::vector<double> residuals;
  for (double t : own->beat_times_s) {
    if (t < mo.dance_start_s) continue;
    const auto it = std::lower_bound(e.beat_times_s.begin(), e.beat_times_s.end(), t);
    double best = std::numeric_limits<double>::infinity();
    if (it != e.beat_times_s.end()) best = *it - t;
    if (it != e.beat_times_s.begin() && std::abs(t - *(it - 1)) < std::abs(best)) best = *(it - 1) - t;
    if (std::abs(best) <= 0.5 * period) residuals.push_back(-best);
  }
  sy.residual_offset_s = median(residuals);
  sy.phase_agrees = std::abs(sy.residual_offset_s) <= k_phase_agree_s;
  sy.suggested_offset_s = sy.given_offset_s - sy.residual_offset_s;
  if (!sy.tempo_agrees) {
    sy.note = fmt2("motion tempo %.2f BPM and audio tempo %.2f BPM disagree", sy.motion_bpm, sy.audio_bpm) +
              " (is this the song of this capture?)";
  } else if (!sy.phase_agrees) {
    sy.note = fmt("motion beats are %+.3f s from the audio beats: the capture may not be synced to the song", sy.residual_offset_s) +
              fmt("; try --audio-offset %.3f", sy.suggested_offset_s);
  } else {
    sy.note = "motion and audio agree on tempo and beat phase";
  }
  e.notes.push_back("sync: " + sy.note);

  // Phrase: the audio decides when it is clear, else the motion (with the audio's evidence added).
  std::vector<double> song_beats;
  for (double t : e.beat_times_s) song_beats.push_back(t + o.audio_offset_s);
  const std::vector<double> aev = audio_phrase_evidence(au.onsets, song_beats);
  const phrase_result pa = phrase_viterbi(aev, o.detect_phrase_shifts, o.shift_penalty, 1.0, e.beat_times_s);
  if (pa.confidence >= k_audio_phrase_decisive) {
    apply_phrase(e, pa, {0.0, estimate_source::audio, ": band-level novelty and beat accents (clear)"});
  } else {
    std::vector<double> mev = motion_phrase_evidence(mo.signals(), e.beat_times_s);
    for (std::size_t k = 0; k < mev.size() && k < aev.size(); ++k) mev[k] += 0.5 * aev[k];
    zscore(mev);
    estimate_origin src{
        0.0, estimate_source::motion,
        fmt(" (audio phrase evidence ambiguous, confidence %.2f) with the audio's evidence added",
            pa.confidence)};
    const phrase_result pm = decide_phrase(mev, o, e.beat_times_s, src);
    apply_phrase(e, pm, src);
  }
  return e;
}

}  // namespace dancecut

namespace dancecut {

result<novelty_envelope> motion_onset_envelope(const analysed_motion& am, const rhythm_options& o) {
  if (auto s = o.validate(); !s) return s.error();
  if (!am.signals) return no_signals(am).error();
  result<motion_analysis> ma = analyse_motion_rhythm(am, o);
  if (!ma) return std::move(ma).take_error();
  return std::move(ma->envelope);
}

}  // namespace dancecut
