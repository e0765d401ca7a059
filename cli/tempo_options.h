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

#include <CLI/CLI.hpp>
#include <optional>
#include <string>

#include "dancecut/features/feature_set.h"
#include "dancecut/io/motion_file.h"
#include "dancecut/segment/count_grid.h"
#include "dancecut/segment/report.h"
#include "dancecut/segment/segmentation.h"
#include "dancecut/skeleton/body.h"
#include "dancecut/skeleton/motion.h"

namespace dancecut::cli {

struct tempo_options {
  double bpm = 0.0;            // 0 = not given
  double start_s = -1.0;       // < 0 = not given
  std::string beats_path;
  int phrase = 8;
  int phrase_offset = -1;      // < 0 = not given
  std::string audio_path;
  double audio_offset_s = 0.0;
};

// Adds the options above to `cmd`, writing into `o` (which must outlive parsing).
void add_tempo_options(CLI::App& cmd, tempo_options& o);

// A count grid and the description of where its tempo came from.
struct resolved_tempo {
  count_grid grid;
  tempo_source source;
};

// Builds the grid for motion `m`: from --beats, from --bpm + --start, or by estimation (see the
// file comment). Dies (exit 2) with a clear message on bad values (bpm <= 0, --phrase not 4 or 8,
// --bpm with --beats, an unreadable beat file) or when estimation fails; the message says which
// options would give the tempo by hand.
resolved_tempo resolve_tempo(const tempo_options& o, const motion& m, const joint_mapping* mapping = nullptr);

// The feature thresholds as command-line options (shared by segment, features, plot, view):
// --symmetry-threshold DEG, --alpha S, --landing-speed LEG_PER_S, --takeoff-accel LEG_PER_S2,
// --lift-height LEG, --effort-smoothing S, --include-reference-pose, and --joints FILE (a role
// mapping for unknown skeletons, stored in `joints_path`). Defaults are feature_options{}.
struct analysis_options {
  feature_options features{};
  std::string joints_path;
  motion_read_options read;  // --animation, --fps (motion_input.h)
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

// Reads the --joints mapping when given (dies on a bad file); the returned pointer is null when
// no mapping was given, else points into `storage`.
const joint_mapping* load_mapping(const analysis_options& o, joint_mapping& storage);

// A dance read and analysed the way every analysing command does it: the motion, the --joints
// mapping (when given), the body roles, the features and the count grid.
struct analysed_dance {
  motion m;
  std::optional<joint_mapping> mapping;
  body_roles roles;
  feature_set features;
  resolved_tempo tempo;

  const joint_mapping* mapping_or_null() const { return mapping ? &*mapping : nullptr; }
};

// Reads the BVH at `path`, finds its roles, extracts the features with `a`, and resolves the
// count grid with `t` (given or estimated). Dies (exit 2) with the reader's or the analysis's
// message on failure.
analysed_dance analyse_dance(const std::string& path, const analysis_options& a, const tempo_options& t);

// Segments an analysed dance with the --method options; dies (exit 2) on a bad method or value.
segmentation segment_dance(const analysed_dance& d, const method_options& o);

}  // namespace dancecut::cli
