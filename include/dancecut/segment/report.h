// Writing a segmentation: text for a terminal, JSON (docs/formats/segments-json.md, format
// "dancecut-segments" version 1), CSV (one boundary per row) and an Audacity label track.
#pragma once

#include <optional>
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

#include "dancecut/features/feature_set.h"
#include "dancecut/segment/count_grid.h"
#include "dancecut/segment/segmentation.h"

namespace dancecut {

inline constexpr const char* k_segments_format = "dancecut-segments";
inline constexpr int k_segments_format_version = 1;

// How the count grid's tempo was obtained.
enum class tempo_kind {
  manual,           // given: --bpm with --start
  beats,            // given: --beats FILE
  estimated,        // estimated from the motion
  estimated_audio,  // estimated from the song and the motion
};
// The kind as the outputs write it: "manual", "beats", "estimated", "estimated_audio".
std::string_view tempo_kind_name(tempo_kind k);

// Where the count grid came from, for the output's "tempo" block.
struct tempo_source {
  tempo_kind kind = tempo_kind::manual;
  std::string description;   // one human sentence: "--bpm 130 --start 2.8", "estimated from motion"
  double bpm = 0.0;          // the tempo asked for or estimated (the grid's mean when from beats)
  double start_s = 0.0;      // time of count 0
  std::string beats_file;    // the --beats file, if any
  std::optional<double> tempo_confidence;   // estimators only, 0..1
  std::optional<double> phase_confidence;   // estimators only, 0..1
  std::optional<double> shift_min_confidence;  // estimators only: a 4-count shift moves the phrases from this confidence
};

// Everything a report says about its input beyond the features.
struct report_context {
  std::string input_path;
  tempo_source tempo;
  std::string content_hash;  // the input file's content hash (core/content_hash.h); not written when empty
  std::vector<std::string> warnings;  // about the input (frame rate, channels): JSON input.warnings
};

// Text: a short header (input, tempo, method) and one line per segment: its number, counts,
// "P.C" labels, frames, times and the cues of its starting boundary.
void write_segmentation_text(std::ostream& out, const segmentation& s, const feature_set& f, const count_grid& g,
                             const report_context& ctx);
// The `parameters` object of the JSON below alone (every feature and segmentation parameter
// used, with its unit), compact: for other outputs that must carry the same block (clips'
// index.json).
std::string segmentation_parameters_json(const feature_set& f, const segmentation& s);
// JSON as documented in docs/formats/segments-json.md.
void write_segmentation_json(std::ostream& out, const segmentation& s, const feature_set& f, const count_grid& g,
                             const report_context& ctx);
// CSV: header "count,label,frame,time_s,cues,score", one boundary per row, cues joined by '+'.
void write_segmentation_csv(std::ostream& out, const segmentation& s, const count_grid& g);
// Audacity label track: "start_s<TAB>end_s<TAB>label" per segment, label "P.C-P.C cues".
void write_segmentation_audacity(std::ostream& out, const segmentation& s, const count_grid& g);

}  // namespace dancecut
