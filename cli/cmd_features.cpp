// dancecut features FILE.bvh [--bpm B --start S] --csv [-o OUT]: the per-frame signals the rules
// use (docs/cli/features.md, docs/features.md).
#include <memory>
#include <optional>

#include "common.h"
#include "dancecut/features/feature_set.h"
#include "dancecut/features/features_csv.h"
#include "dancecut/io/motion_file.h"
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
  motion m = unwrap(read_motion(o.path, o.analysis.read));
  joint_mapping mapping_storage;
  const joint_mapping* mapping = load_mapping(o.analysis, mapping_storage);
  const body_roles roles = find_body_roles(m.skeleton, mapping);
  const feature_set f = unwrap(extract_features(m, o.analysis.features, &roles));
  // Counts are optional here: only when the user gives a tempo.
  std::optional<resolved_tempo> tempo;
  if (o.tempo.bpm != 0.0 || o.tempo.start_s != -1.0 || !o.tempo.beats_path.empty() || !o.tempo.audio_path.empty())
    tempo = resolve_tempo(o.tempo, m, mapping);
  write_output(o.output, [&](std::ostream& out) { write_features_csv(out, f, tempo ? &tempo->grid : nullptr); });
}

}  // namespace

void register_features(CLI::App& app) {
  auto o = std::make_shared<features_cli>();
  auto* sub = app.add_subcommand("features", "Write the per-frame signals the segmentation rules use, as CSV");
  sub->add_option("file", o->path, "Motion file: BVH, FBX, glTF or Collada")->required();
  sub->add_flag("--csv", o->csv, "Write CSV (the only format; accepted for clarity)");
  add_tempo_options(*sub, o->tempo);
  add_analysis_options(*sub, o->analysis);
  sub->add_option("-o,--output", o->output, "Output file (default: standard output); written atomically");
  sub->callback([o] { run_features(*o); });
}

}  // namespace dancecut::cli
