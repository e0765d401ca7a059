// dancecut view FILE.bvh [FILE.bvh ...] [tempo options] [--method M] [--audio SONG] -o report.html:
// one self-contained HTML page with the dancers in 3D, the count grid and the segments on one
// timeline, and the song (docs/cli/view.md, docs/viewer.md).
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "common.h"
#include "dancecut/bvh/reader.h"
#include "dancecut/features/feature_set.h"
#include "dancecut/segment/segmentation.h"
#include "dancecut/view/report.h"
#include "segments_option.h"
#include "tempo_options.h"

namespace dancecut::cli {

namespace {

struct view_cli {
  std::vector<std::string> paths;
  std::vector<std::string> segments_paths;  // --segments, one per file in order
  std::string output;
  std::string title;
  bool edit = false;
  std::string annotator;  // --annotate NAME
  bool show_segments = false;
  tempo_options tempo;
  analysis_options analysis;
  method_options methods;
};

// Annotator names go into truth files and their comments: printable, no '#', ',' or newline.
void check_annotator(const std::string& name) {
  if (name.empty() || name.size() > 64)
    die_usage("--annotate needs a name of 1 to 64 characters (the annotator's)");
  for (const char c : name) {
    const unsigned char u = static_cast<unsigned char>(c);
    if (u < 32 || u == 127 || c == '#' || c == ',' || c == '"' || c == '\\') {
      die_usage("--annotate \"" + name +
                "\": the name may not hold control characters, '#', ',', '\"' or '\\'; it is written into "
                "the truth file");
    }
  }
}

void run_view(const view_cli& o) {
  if (o.output.empty())
    die_usage("view writes an HTML page: give it a file with -o report.html (or -o - for standard output)");
  if (!view_page_available()) {
    die(make_error(
        error_code::missing,
        "this dancecut was built without the viewer page (viewer/node_modules was missing when cmake "
        "ran): run `npm ci` in the source tree's viewer/ folder, re-run cmake and rebuild"));
  }
  if (o.edit && !o.annotator.empty())
    die_usage("--edit and --annotate are two modes of the page; give one of them");
  if (!o.annotator.empty()) check_annotator(o.annotator);
  if (o.show_segments && o.annotator.empty())
    die_usage("--show-segments is for --annotate (the other modes always show them)");
  if (!o.segments_paths.empty() && o.segments_paths.size() != o.paths.size()) {
    die_usage("give one --segments file per BVH file, in the same order (" + std::to_string(o.paths.size()) +
              " files, " + std::to_string(o.segments_paths.size()) + " --segments)");
  }
  (void)parse_method(o.methods.method_name);  // a bad name fails before the analysis

  // When the counts are given (--beats, or --bpm with --start), the song is only played; otherwise
  // it also helps estimate them.
  tempo_options for_grid = o.tempo;
  if (!o.tempo.beats_path.empty() || o.tempo.manual_grid() || !o.segments_paths.empty()) for_grid.audio_path.clear();

  std::vector<std::unique_ptr<segmented_dance>> loaded;
  for (std::size_t i = 0; i < o.paths.size(); ++i) {
    const std::string segments = o.segments_paths.empty() ? std::string() : o.segments_paths[i];
    loaded.push_back(std::make_unique<segmented_dance>(
        analyse_and_segment(o.paths[i], o.analysis, for_grid, o.methods, segments)));
  }

  std::vector<view_dancer> dancers;
  for (std::size_t i = 0; i < loaded.size(); ++i) {
    const segmented_dance& d = *loaded[i];
    view_dancer v;
    v.name = std::filesystem::path(o.paths[i]).stem().string();
    v.source_motion = &d.dance.m;
    v.grid = &d.dance.tempo.grid;
    v.segments = &d.seg;
    v.tempo_source = d.dance.tempo.source.description;
    v.joints = d.dance.mapping_or_null();
    v.content_hash = d.content_hash;
    v.segments_document = d.segments_document;
    dancers.push_back(std::move(v));
  }
  std::unique_ptr<view_audio> audio;
  if (!o.tempo.audio_path.empty()) {
    audio = std::make_unique<view_audio>(unwrap(read_view_audio(o.tempo.audio_path, o.tempo.audio_offset_s)));
  }
  view_page_options po;
  po.title = o.title;
  po.generator = std::string("dancecut ") + version_string();
  po.mode = o.edit ? view_mode::edit : (o.annotator.empty() ? view_mode::view : view_mode::annotate);
  po.annotator = o.annotator;
  po.show_automatic = o.show_segments;
  const std::string page = unwrap(render_view_page(dancers, audio.get(), po));
  write_output(o.output, [&](std::ostream& out) { out << page; });
}

}  // namespace

void register_view(CLI::App& app) {
  auto o = std::make_shared<view_cli>();
  auto* sub = app.add_subcommand(
      "view",
      "Write a self-contained HTML page: the dance in 3D with its counts and segments (--audio SONG "
      "is also embedded and played in sync: song time = capture time + --audio-offset)");
  sub->add_option("files", o->paths,
                  "Motion files: BVH, FBX, glTF, Collada, VMD with --model (several dancers are shown side "
                  "by side on one timeline)")
      ->required()
      ->check(CLI::ExistingFile);
  add_tempo_options(*sub, o->tempo);
  add_method_options(*sub, o->methods);
  add_analysis_options(*sub, o->analysis);
  sub->add_option(
      "--segments", o->segments_paths,
      "Show the boundaries of this segments JSON instead of segmenting (one per BVH file, in order; "
      "segment --format json, or saved by --edit)");
  sub->add_flag(
      "--edit", o->edit,
      "Edit mode: click a count to toggle a boundary, drag a segment edge, undo/redo; Save downloads "
      "the segments JSON and a truth file");
  sub->add_option("--annotate", o->annotator,
                  "Annotation mode for the annotator NAME: mark where a new unit starts while watching, then "
                  "review; downloads a truth file tagged with NAME and the take's content hash");
  sub->add_flag("--show-segments", o->show_segments, "With --annotate: also show the automatic segments");
  sub->add_option("--title", o->title, "Page title (default: the dancers' names)");
  sub->add_option("-o,--output", o->output, "The HTML file to write (atomically); - for standard output")
      ->required();
  sub->callback([o] { run_view(*o); });
}

}  // namespace dancecut::cli
