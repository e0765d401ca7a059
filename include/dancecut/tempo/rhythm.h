// Rhythm without hand work: tempo, beats, dance start and phrase phase estimated from the motion,
// from the song's audio, or from both (issue 4).
//
// This is the entry point the segmenter calls when the user gives no --bpm. One tempo machinery
// (include/dancecut/tempo/tempo_search.h and beat_tracker.h) serves both sources:
//   novelty envelope at a known rate (audio: spectral-flux onset strength, include/dancecut/audio/;
//   motion: joint deceleration hits, speed minima, Weight Effort minima, foot landings, hip bounce,
//   include/dancecut/tempo/motion_novelty.h)
//   -> tempo search over 60-200 BPM (Fourier x autocorrelation tempogram product, Peeters 2007,
//      with explicit x2, x1/2, x3/2, x2/3 candidate checks)
//   -> dynamic-programming beat tracking (Ellis 2007, J. New Music Research 36(1))
//   -> confidences in [0, 1].
// Dance start = end of the still lead-in; count 0 = first beat of the dance; phrase phase = which
// beat is count 1 of the 8-count, by a Viterbi over phrase positions that may take a 4-count
// phrase where the motion (or music) shows one. See docs/tempo.md.
//
// Time convention: every time in a rhythm_estimate is CAPTURE time (seconds from motion frame 0).
// For audio, capture time = song time - audio_offset_s. With audio only, capture time is song time
// minus the offset too (0 when no offset is given).
#pragma once

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "dancecut/analysis/analysed_motion.h"
#include "dancecut/audio/audio_file.h"
#include "dancecut/core/error.h"
#include "dancecut/skeleton/body.h"
#include "dancecut/skeleton/motion.h"

namespace dancecut {

// Where an estimate came from.
enum class estimate_source {
  motion,  // the motion's signals
  audio,   // the song's onsets (with motion too: the audio's beats, the motion's start)
  given,   // the user's value (--bpm, --start)
  prior,   // a default the evidence was too weak to overrule (count 0 taken as count 1)
};
// The source as text: "motion", "audio", "given", "prior".
std::string_view estimate_source_name(estimate_source s);

// How sure an estimate is and where it came from.
struct estimate_origin {
  double confidence = 0.0;  // 0 = a guess, 1 = unambiguous evidence; see docs/tempo.md per field
  estimate_source source = estimate_source::motion;
  std::string detail;  // the reason, as it follows the source's name in text (": ...", " (...)"), or ""
};
// The origin as one line of text: the source's name then the detail ("motion: body speed leaves
// the still lead-in", "given"): the JSON's "source" field and the text report's.
std::string estimate_origin_text(const estimate_origin& o);

// A 4-count (half-phrase) shift of the 8-count grid: from beat `beat_index` on, phrases start 4
// counts later (or earlier) than the grid before it would have put them.
struct phrase_shift {
  std::size_t beat_index = 0;  // index into rhythm_estimate::beat_times_s where the new grid's count 1 is
  double time_s = 0.0;         // capture time of that beat
  double confidence = 0.0;     // 0..1: how much better the shifted grid explains the evidence
};

// What the song and the capture agree on when both are given (section 3 of issue 4).
struct audio_sync {
  bool checked = false;           // true when both audio and motion were analysed
  double given_offset_s = 0.0;    // the --audio-offset used (song time at capture time 0)
  double residual_offset_s = 0.0; // motion beats minus audio beats (capture time), median; the song
                                  // should be moved by this much to line up with the motion
  double suggested_offset_s = 0.0;  // given_offset_s - residual_offset_s (coarse + beat-phase search)
  double motion_bpm = 0.0;        // the motion's own tempo estimate
  double audio_bpm = 0.0;         // the audio's own tempo estimate
  bool tempo_agrees = false;      // motion and audio tempi within 2 % (no factor 2 or 2/3)
  bool phase_agrees = false;      // |residual_offset_s| <= 70 ms (the MIREX beat window)
  std::string note;               // human-readable summary of any disagreement
};

// The result: everything seg needs to build a count grid.
struct rhythm_estimate {
  double bpm = 0.0;                 // beats per minute (mean over the tracked beats)
  estimate_origin bpm_origin;
  double dance_start_s = 0.0;       // end of the still lead-in (0 when the dance starts at once)
  estimate_origin dance_start_origin;
  double count0_s = 0.0;            // time of count 0: the first beat of the dance
  estimate_origin count0_origin;
  std::vector<double> beat_times_s;  // every beat from count 0 to the end, increasing; [0] == count0_s
  std::vector<double> beat_strength; // per beat, 0..1: the envelope at the beat over its 95th percentile
  std::size_t phrase_offset_beats = 0;  // 0..7: beat_times_s[phrase_offset_beats] is the first count 1
  estimate_origin phrase_origin;
  std::vector<std::size_t> phrase_start_beats;  // indices into beat_times_s of every count 1
  std::vector<phrase_shift> shifts;   // 4-count shifts found (empty when none)
  audio_sync sync;                    // filled when both sources were used
  std::vector<double> tempo_candidates_bpm;  // best first: the candidates considered (x2, /2, x2/3...)
  std::vector<double> tempo_candidate_scores;  // their scores, same order
  std::vector<std::pair<std::string, double>> parameters;  // every threshold used, name with unit
  std::vector<std::string> notes;     // what was decided and why, in order
};

// Which signals the estimate may use.
enum class rhythm_source { motion, audio, combined };

struct rhythm_options {
  double min_bpm = 60.0;   // tempo search range, BPM; dances use 60-200 (issue 4)
  double max_bpm = 200.0;
  // Prior over tempo: log-normal centred on `prior_bpm` with `prior_octaves` standard deviation
  // (in octaves). Weak on purpose: it only breaks ties between x2 / x1/2 candidates of equal evidence.
  double prior_bpm = 120.0;
  double prior_octaves = 1.0;
  std::optional<double> known_bpm;      // skip the tempo search (beats are still tracked)
  std::optional<double> known_count0_s; // skip the dance-start / count-0 search
  // Ellis 2007 DP tightness: how strongly beat intervals are held to the period (librosa's default).
  double tightness = 100.0;
  // Still lead-in (motion_novelty.h, find_dance_start): the body holds its opening pose while the
  // mean displacement of its points from that pose stays below this many body heights (0.03 =
  // 5 cm for a 1.6 m dancer: larger than tracking jitter, smaller than any dance step).
  double still_displacement_height = 0.03;
  bool detect_phrase_shifts = true;     // allow 4-count phrases in the 8-count grid
  double shift_penalty = 2.0;           // Viterbi cost of a 4-count phrase, in units of novelty std
  double audio_offset_s = 0.0;          // song time at capture time 0 (--audio-offset)
  const joint_mapping* mapping = nullptr;  // --joints, when the names are not a known convention

  // ok, or error_code::value naming the first field out of range: min_bpm > 0, max_bpm > min_bpm,
  // prior_bpm > 0, prior_octaves > 0, tightness >= 0, a known tempo in (0, 1000], a known count 0
  // >= 0 s, still_displacement_height > 0, shift_penalty >= 0, all finite.
  status validate() const;
};

// Rhythm from an analysed motion (analysis/analysed_motion.h), which must hold the tempo's motion
// signals (analysis_options::want_tempo_signals; error_code::usage otherwise). Fails as below.
result<rhythm_estimate> estimate_rhythm(const analysed_motion& motion, const rhythm_options& options = {});

// Rhythm from the motion alone (analyse_motion without the features, then the call above). Fails (error_code::missing) when the skeleton lacks the roles
// needed (wrists, ankles, hips), (error_code::value) when the motion is shorter than 4 s after its
// lead-in or has no movement at all.
result<rhythm_estimate> estimate_rhythm(const motion& m, const rhythm_options& options = {});

// Rhythm from a song (WAV, FLAC, OGG, MP3 through libsndfile) alone. Times are capture times
// (song time - options.audio_offset_s). Fails (error_code::io) when the file cannot be read,
// (error_code::value) when it is shorter than 4 s or silent.
result<rhythm_estimate> estimate_rhythm_from_audio(const std::filesystem::path& song,
                                                   const rhythm_options& options = {});
// The same on a song already decoded (read_audio): a caller that reads the samples too decodes
// the file once. Messages name `song.source`.
result<rhythm_estimate> estimate_rhythm_from_audio(const audio_clip& song, const rhythm_options& options = {});

// Both: the audio beats win on timing, the motion decides the phrase phase when the audio is
// ambiguous, and disagreements (tempo, phase, offset) are reported in `sync` and `notes`.
result<rhythm_estimate> estimate_rhythm_combined(const motion& m, const std::filesystem::path& song,
                                                 const rhythm_options& options = {});
// The same on an analysed motion (with the tempo's signals): the motion is not analysed again.
result<rhythm_estimate> estimate_rhythm_combined(const analysed_motion& motion, const std::filesystem::path& song,
                                                 const rhythm_options& options = {});

// The estimate as a JSON object (docs/formats/tempo-json.md), `indent` spaces (-1 = one line).
std::string rhythm_estimate_json(const rhythm_estimate& e, int indent = 2);

// The estimate as a short human-readable report (the CLI's text format).
std::string rhythm_estimate_text(const rhythm_estimate& e);

}  // namespace dancecut
