// dancecut segment FILE.bvh [tempo options] [--method M] [--format text|json|csv|audacity] [-o OUT]:
// choreography boundaries on the music's counts (docs/cli/segment.md, docs/segmentation.md).
#include <future>
#include <memory>

#include "common.h"
#include "dancecut/bvh/reader.h"
#include "dancecut/core/content_hash.h"
#include "dancecut/features/feature_set.h"
#include "dancecut/segment/report.h"
#include "dancecut/segment/segmentation.h"
#include "tempo_options.h"

namespace dancecut::cli {

namespace {

struct segment_cli {
  std::string path;
  std::string format;
  std::string output;
  tempo_options tempo;
  analysis_options analysis;
  method_options methods;
};

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

void run_segment(const segment_cli& o) {
  std::string format = o.format;
  if (format.empty()) {
    if (ends_with(o.output, ".json")) format = "json";
    else if (ends_with(o.output, ".csv")) format = "csv";
    else if (ends_with(o.output, ".txt") || ends_with(o.output, ".labels")) format = "audacity";
    else format = (o.output.empty() || o.output == "-") && !stdout_is_terminal() ? "json" : "text";
  }
  if (format != "text" && format != "json" && format != "csv" && format != "audacity")
    die_usage("unknown --format \"" + format + "\"; expected text, json, csv or audacity");
  (void)parse_method(o.methods.method_name);  // a bad name fails before the analysis
  // The content hash the JSON and text reports carry, on a thread of its own while the motion is
  // analysed (XXH3 over a second read of the file: ~6 ms of one core on a 10-minute take, mostly the
  // kernel copying the file again; FNV-1a took 25 ms).
  const bool reports_hash = format == "json" || format == "text";
  std::future<result<std::string>> hash;
  if (reports_hash)
    hash = std::async(std::launch::async, [path = o.path] { return file_content_hash(path); });
  const analysed_dance d = analyse_dance(o.path, o.analysis, o.tempo);
  const segmentation s = segment_dance(d, o.methods);
  const feature_set& f = d.features;
  const resolved_tempo& tempo = d.tempo;
  const report_context ctx{o.path, tempo.source, reports_hash ? unwrap(hash.get()) : std::string(),
                           d.warnings};
  write_output(o.output, [&](std::ostream& out) {
    if (format == "json") write_segmentation_json(out, s, f, tempo.grid, ctx);
    else if (format == "csv") write_segmentation_csv(out, s, tempo.grid);
    else if (format == "audacity") write_segmentation_audacity(out, s, tempo.grid);
    else write_segmentation_text(out, s, f, tempo.grid, ctx);
  });
}

}  // namespace

void register_segment(CLI::App& app) {
  auto o = std::make_shared<segment_cli>();
  auto* sub = app.add_subcommand("segment", "Cut a dance into choreography units on the music's counts");
  sub->add_option("file", o->path, "Motion file: BVH, FBX, glTF, Collada, or VMD with --model")->required();
  add_tempo_options(*sub, o->tempo);
  add_method_options(*sub, o->methods);
  add_analysis_options(*sub, o->analysis);
  sub->add_option("--format", o->format,
                  "text, json, csv or audacity (default: from -o's extension, else text on a terminal, json "
                  "when piped)");
  sub->add_option("-o,--output", o->output, "Output file (default: standard output); written atomically");
  sub->callback([o] { run_segment(*o); });
}

}  // namespace dancecut::cli
