#include "segments_option.h"

#include <sstream>

#include "common.h"
#include "dancecut/core/content_hash.h"
#include "dancecut/segment/report.h"

namespace dancecut::cli {

void add_segments_option(CLI::App& cmd, std::string& path) {
  cmd.add_option("--segments", path,
                 "Use the boundaries of this segments JSON (segment --format json, or saved by view --edit) "
                 "instead of segmenting; it must be made for this take");
}

segmented_dance analyse_and_segment(const std::string& path, const analysis_options& analysis,
                                    const tempo_options& tempo, const method_options& methods,
                                    const std::string& segments_path) {
  segmented_dance out;
  if (segments_path.empty()) {
    out.dance = analyse_dance(path, analysis, tempo);
    out.seg = segment_dance(out.dance, methods);
    out.content_hash = unwrap(file_content_hash(path));
    out.parameters_json = segmentation_parameters_json(out.dance.features, out.seg);
    std::ostringstream doc;
    const report_context ctx{path, out.dance.tempo.source, out.content_hash, {}};
    write_segmentation_json(doc, out.seg, out.dance.features, out.dance.tempo.grid, ctx);
    out.segments_document = doc.str();
    return out;
  }
  // Read the file first: a wrong file should not cost an analysis.
  const segments_document doc = unwrap(read_segments_file(segments_path));
  const bool tempo_given =
      tempo.bpm.has_value() || tempo.start_s.has_value() || !tempo.beats_path.empty() || tempo.phrase_offset.has_value();
  if (tempo_given && !doc.count_times_s.empty()) {
    die_usage("--segments " + segments_path +
              " carries its own count grid (tempo.count_times_s); leave out --bpm, --start, --beats and "
              "--phrase-offset");
  }
  out.dance = analyse_motion(path, analysis);
  out.content_hash = unwrap(file_content_hash(path));
  // A file written before XXH3 is checked with the FNV-1a hash it records.
  const hash_algorithm recorded = content_hash_algorithm(doc.content_hash);
  const std::string same_kind =
      recorded == hash_algorithm::xxh3_64 ? out.content_hash : unwrap(file_content_hash(path, recorded));
  check(check_segments_take(doc, out.dance.m.num_frames, out.dance.m.frame_time_s, same_kind, path));
  if (tempo_given) {
    out.dance.tempo = resolve_tempo(tempo, out.dance.m, out.dance.mapping_or_null());
  } else {
    out.dance.tempo.grid = unwrap(segments_grid(doc));
    out.dance.tempo.source = doc.tempo;
    out.dance.tempo.source.description = (doc.edited() ? "edited segments " : "segments ") + segments_path +
                                         " (" + doc.tempo.description + ")";
  }
  out.seg = unwrap(segmentation_from_document(doc, out.dance.tempo.grid));
  out.parameters_json = doc.parameters_json;
  out.segments_document = doc.text;
  out.given = true;
  return out;
}

}  // namespace dancecut::cli
