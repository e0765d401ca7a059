// Reading a segments JSON (format "dancecut-segments", docs/formats/segments-json.md): what
// `dancecut segment --format json` writes and what the viewer's edit mode saves ("source":
// "edited", the method's own boundaries kept beside the edited ones). Every command that takes
// boundaries from a file (`eval PRED.json`, `cut/plot/view --segments FILE.json`) reads them here.
//
//   auto doc = read_segments_file("edited.json");                       // format, version, fields
//   check(check_segments_take(*doc, m.num_frames, m.frame_time_s, *file_content_hash(bvh), bvh));
//   auto grid = segments_grid(*doc);                                     // the counts it was made on
//   auto seg = segmentation_from_document(*doc, *grid);                  // boundaries + segments
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "dancecut/core/error.h"
#include "dancecut/segment/count_grid.h"
#include "dancecut/segment/report.h"
#include "dancecut/segment/segmentation.h"

namespace dancecut {

// "source" of a segments document.
inline constexpr const char* k_segments_source_automatic = "automatic";  // a method's output
inline constexpr const char* k_segments_source_edited = "edited";        // saved by `view --edit`

// One boundary as the file gives it.
struct segments_boundary {
  std::size_t count = 0;   // 0-based count index
  double time_s = -1.0;    // its time in the file, -1 when absent
  std::uint32_t cues = 0;  // bit set of `cue` (unknown cue names are ignored)
  double score = 0.0;
};

struct segments_document {
  std::string path;                                  // where it was read from (for messages)
  int version = 0;                                   // the format version (1)
  std::string origin = k_segments_source_automatic;  // the "source" field: "automatic" or "edited"
  std::string method;                                // the method that made the automatic boundaries
  // input
  std::string input_path;     // the BVH path the file was made from
  std::size_t frames = 0;     // its frame count
  double frame_time_s = 0.0;  // its frame time, s
  std::string content_hash;   // its content hash (core/content_hash.h); empty in older files
  // tempo
  tempo_source tempo;  // kind, description, bpm, start_s, beats file, confidences
  double mean_bpm = 0.0;
  std::size_t counts = 0;  // number of counts of the grid
  int phrase_length = 8;
  int phrase_offset = 0;
  std::vector<double> count_times_s;  // every count's time; empty in older files
  // boundaries
  std::vector<segments_boundary> boundaries;            // the ones to use (edited, for an edited file)
  std::vector<segments_boundary> automatic_boundaries;  // the method's own (= boundaries when automatic)
  std::string parameters_json;                          // the "parameters" object, compact ("{}" when absent)
  std::vector<double>
      count_scores;  // diagnostics.count_scores: the dancecut method's score per count, or empty
  std::string text;                                     // the whole document, compact, for re-embedding it

  bool edited() const { return origin == k_segments_source_edited; }
};

// Parses a segments document. Fails with error_code::syntax (source named, JSON position when the
// text is not JSON) when it is not a "dancecut-segments" object, error_code::value for a newer
// major version, and with the field's name and what was expected for a missing or mistyped
// field (boundaries[i].count must be an integer >= 0).
result<segments_document> parse_segments_json(std::string_view text, std::string_view source);

// Reads and parses a segments file (error_code::io when it cannot be read).
result<segments_document> read_segments_file(const std::filesystem::path& path);

// The count grid the document was made on: its tempo.count_times_s when present, else the
// tempo.beats_file when it can still be read, else a constant tempo from tempo.start_s,
// tempo.mean_bpm and tempo.counts. Fails with error_code::missing when it has none of these.
result<count_grid> segments_grid(const segments_document& d);

// Refuses a document made for another take: error_code::usage saying what the file was made for
// and what `take_name` is, when the frame count or frame time differs or both content hashes are
// known and differ.
status check_segments_take(const segments_document& d, std::size_t frames, double frame_time_s,
                           std::string_view content_hash, std::string_view take_name);

// The document's boundaries as a segmentation on `grid`: frames and times from the grid (the
// boundaries stay on counts), segments from segments_from_boundaries, the method parsed from
// d.method (dancecut when unknown). Fails with error_code::range when a boundary's count is outside
// the grid, error_code::usage when the grid's frame count or frame time is not the document's.
result<segmentation> segmentation_from_document(const segments_document& d, const count_grid& grid);

}  // namespace dancecut
