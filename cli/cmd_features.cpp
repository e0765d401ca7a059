// dancecut features FILE.bvh [--bpm B --start S] --csv [-o OUT]: the per-frame signals the rules
// use (docs/cli/features.md, docs/features.md).
#include <memory>
#include <optional>

#include "common.h"
#include "dancecut/bvh/reader.h"
#include "dancecut/features/feature_set.h"
#include "dancecut/features/features_csv.h"
#include "tempo_options.h"

namespace dancecut::cli {

namespace {

struct features_cli {
  std::string path;
  bool csv = false;
  std::string output;
  tempo_options tempo;
  analysis_options analysis;
};

void run_features(const features_cli& o) {
  motion m = read_motion(o.path);
  joint_mapping mapping_storage;
  const joint_mapping* mapping = load_mapping(o.analysis, mapping_storage);
  check_mapping(m, mapping);
  // Counts are optional here: only when the user gives a tempo.
  const bool counted = o.tempo.any_given();
  const tempo_request request = to_request(o.tempo);
  if (counted) check_in(request.validate(), m.source);
  dancecut::analysis_options ao;
  ao.features = o.analysis.features;
  ao.want_tempo_signals = counted && request.estimates();
  const analysed_motion a = unwrap_in(analyse_motion(m, ao, mapping), m.source);
  const feature_set& f = *a.features;
  std::optional<resolved_tempo> tempo;
  if (counted) tempo = unwrap_in(dancecut::resolve_tempo(a, request), m.source);
  write_output(o.output, [&](std::ostream& out) { write_features_csv(out, f, tempo ? &tempo->grid : nullptr); });
}

}  // namespace

void register_features(CLI::App& app) {
  auto o = std::make_shared<features_cli>();
  auto* sub = app.add_subcommand("features", "Write the per-frame signals the segmentation rules use, as CSV");
  sub->add_option("file", o->path, "Motion file: BVH, FBX, glTF, Collada, or VMD with --model")->required();
  sub->add_flag("--csv", o->csv, "Write CSV (the only format; accepted for clarity)");
  add_tempo_options(*sub, o->tempo);
  add_analysis_options(*sub, o->analysis);
  sub->add_option("-o,--output", o->output, "Output file (default: standard output); written atomically");
  sub->callback([o] { run_features(*o); });
}

}  // namespace dancecut::cli
