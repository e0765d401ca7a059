// --segments FILE.json on cut, plot and view: use the boundaries of a segments file (an edited one
// saved by `view --edit`, or `segment --format json`) instead of segmenting. The file carries its
// count grid; a file made for another take (content hash, frame count or frame time) is refused.
#pragma once

#include <CLI/CLI.hpp>
#include <string>

#include "dancecut/segment/segmentation.h"
#include "dancecut/segment/segments_json.h"
#include "tempo_options.h"

namespace dancecut::cli {

// Adds --segments FILE.json to `cmd`, writing the path into `path`.
void add_segments_option(CLI::App& cmd, std::string& path);

// A dance with its segmentation: made by the --method options, or read from --segments.
struct segmented_dance {
  analysed_dance dance;  // dance.tempo is the file's grid when the segments were given
  segmentation seg;
  std::string content_hash;       // of the BVH file (core/content_hash.h)
  std::string parameters_json;    // the parameter block on record (the file's, when given)
  std::string segments_document;  // the dancecut-segments document (the given file, or this run's)
  bool given = false;             // true when read from --segments
};

// Reads and analyses the BVH at `path`, then segments it with `methods`, or, when `segments_path`
// is not empty, takes the boundaries and count grid of that file. Dies (exit 2) on a bad file, a
// file made for another take, or --bpm/--start/--beats given with a file that carries its counts.
segmented_dance analyse_and_segment(const std::string& path, const analysis_options& analysis,
                                    const tempo_options& tempo, const method_options& methods,
                                    const std::string& segments_path);

}  // namespace dancecut::cli
