// The tempo options shared by segment, features, plot, view and cut, and the one function that
// turns them (and the motion) into a count grid, saying where the tempo came from.
//
//   --bpm B            tempo in beats per minute (with --start: a fixed grid, the paper's setting)
//   --start S          time of count 0 in seconds (capture time)
//   --beats FILE       explicit beat times (one per line, or an Audacity label track)
//   --phrase N         counts per phrase: 8 (default) or 4
//   --phrase-offset K  count index of the first phrase start (default 0, or the estimator's)
//   --audio SONG       estimate the beats from the song (WAV/FLAC/OGG/MP3), with the motion
//   --audio-offset S   song time at capture time 0
// When neither --bpm nor --beats is given, the tempo is estimated (include/dancecut/tempo/rhythm.h):
// from the motion, or from the song and the motion with --audio. --bpm without --start, or
// --start without --bpm, fixes that value and estimates the other.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "dancecut/analysis/analysed_motion.h"
#include "dancecut/analysis/tempo_request.h"
#include "dancecut/features/feature_set.h"
#include "dancecut/segment/count_grid.h"
#include "dancecut/segment/segmentation.h"
#include "dancecut/segment/report.h"
#include "dancecut/skeleton/body.h"
#include "dancecut/skeleton/motion.h"
#include "dancecut/tempo/rhythm.h"

namespace dancecut::cli {

// Unset options are empty optionals (cli/options.h: "unset" is never a number a user can type).
struct tempo_options {
  std::optional<double> bpm;
  std::optional<double> start_s;
  std::string beats_path;
  int phrase = 8;
  std::optional<std::int64_t> phrase_offset;
  std::string audio_path;
  double audio_offset_s = 0.0;

  // --bpm and --start both given: the hand-set grid.
  bool manual_grid() const { return bpm && start_s; }
  // Any tempo option given (features then adds counts to its CSV).
  bool any_given() const { return bpm || start_s || !beats_path.empty() || !audio_path.empty(); }
};

// The accepted ranges (docs/cli.md shows them in every --help):
//   --bpm           10 to 1000 BPM: the count grid's own limit is 1000 BPM (count_grid::from_tempo);
//                   under 10 BPM a count is over 6 s, longer than any dance step.
//   --start         0 to 86400 s (a day of capture); the grid then checks it is inside the motion.
//   --phrase        4 or 8 counts.
//   --phrase-offset 0 to 63 counts.
//   --audio-offset  -3600 to 3600 s: a song and a take more than an hour apart are not one dance.
// Adds the options above to `cmd`, writing into `o` (which must outlive parsing).
void add_tempo_options(CLI::App& cmd, tempo_options& o);

// The request the options make (library: analysis/tempo_request.h); unset options stay unset.
tempo_request to_request(const tempo_options& o);

// The count grid for `m` from the options alone: the library's resolve_tempo on an analysis with
// the tempo's signals only (for callers that hold their features already). Dies (exit 2) with the
// library's message.
resolved_tempo resolve_tempo(const tempo_options& o, const motion& m, const joint_mapping* mapping = nullptr);

// The feature thresholds as command-line options (shared by segment, features, plot, view):
// --symmetry-threshold DEG, --alpha S, --landing-speed LEG_PER_S, --takeoff-accel LEG_PER_S2,
// --lift-height LEG, --effort-smoothing S, --include-reference-pose, and --joints FILE (a role
// mapping for unknown skeletons, stored in `joints_path`). Defaults are feature_options{}.
struct analysis_options {
  feature_options features{};
  std::string joints_path;
};
void add_analysis_options(CLI::App& cmd, analysis_options& o);

// The segmentation parameters as options: --method M, --beta BEATS, --even-tolerance BEATS,
// --score-threshold (dancecut). `method_name` receives the --method text (default "dancecut").
struct method_options {
  std::string method_name = "dancecut";
  segment_options segment{};
};
void add_method_options(CLI::App& cmd, method_options& o);
// The parsed method; dies (exit 2) naming the known methods when the name is unknown.
method parse_method(const std::string& name);

// Dies (exit 2, naming the motion's file) when `mapping` names a joint the motion does not have.
void check_mapping(const motion& m, const joint_mapping* mapping);

// Reads the --joints mapping when given (dies on a bad file); the returned pointer is null when
// no mapping was given, else points into `storage`.
const joint_mapping* load_mapping(const analysis_options& o, joint_mapping& storage);

// Below this tempo confidence (0-1, rhythm_estimate::bpm_origin) the terminal says the estimate
// is unsure and what to give instead (docs/tempo.md, "Unsure tempo").
inline constexpr double k_unsure_tempo_confidence = 0.2;
// Writes that warning on stderr when `est` is below it.
void warn_if_unsure_tempo(const std::string& source, const rhythm_estimate& est);

// A dance read and analysed the way every analysing command does it (library: analyse_dance in
// analysis/tempo_request.h): the motion, the --joints mapping (when given), the body roles, the
// features and the count grid.
struct analysed_dance {
  motion m;
  std::optional<joint_mapping> mapping;
  body_roles roles;
  feature_set features;
  resolved_tempo tempo;
  analysed_motion analysis;  // the rest of the one analysis (its features moved to `features`)
  std::vector<std::string> warnings;  // from read_motion (--fps, suspicious header or channels)

  const joint_mapping* mapping_or_null() const { return mapping ? &*mapping : nullptr; }
};

// Reads the BVH at `path`, analyses it once with `a`'s thresholds and resolves the count grid
// with `t` (given or estimated). Dies (exit 2) with the reader's or the analysis's message.
analysed_dance analyse_dance(const std::string& path, const analysis_options& a, const tempo_options& t);
// The same without the count grid (d.tempo left empty): for boundaries given in a segments file.
analysed_dance analyse_motion(const std::string& path, const analysis_options& a);

// Segments an analysed dance with the --method options; dies (exit 2) on a bad method or value.
segmentation segment_dance(const analysed_dance& d, const method_options& o);

}  // namespace dancecut::cli
