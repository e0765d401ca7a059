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
#include "tempo_options.h"

namespace dancecut::cli {

namespace {

struct view_cli {
  std::vector<std::string> paths;
  std::string output;
  std::string title;
  tempo_options tempo;
  analysis_options analysis;
  method_options methods;
};

// One dancer's inputs, kept alive while the page is built.
struct loaded_dancer {
  motion m;
  count_grid grid;
  segmentation seg;
  std::string tempo_description;
};

void run_view(const view_cli& o) {
  if (o.output.empty()) die_usage("view writes an HTML page: give it a file with -o report.html (or -o - for standard output)");
  if (!view_page_available()) {
    die(make_error(error_code::missing,
                   "this dancecut was built without the viewer page (viewer/node_modules was missing when cmake "
                   "ran): run `npm ci` in the source tree's viewer/ folder, re-run cmake and rebuild"));
  }
  (void)parse_method(o.methods.method_name);  // a bad name fails before the analysis
  joint_mapping mapping_storage;
  const joint_mapping* mapping = load_mapping(o.analysis, mapping_storage);

  // When the counts are given (--beats, or --bpm with --start), the song is only played; otherwise
  // it also helps estimate them.
  tempo_options for_grid = o.tempo;
  if (!o.tempo.beats_path.empty() || o.tempo.manual_grid()) for_grid.audio_path.clear();

  std::vector<std::unique_ptr<loaded_dancer>> loaded;
  for (const std::string& path : o.paths) {
    auto d = std::make_unique<loaded_dancer>();
    analysed_dance a = analyse_dance(path, o.analysis, for_grid);
    d->seg = segment_dance(a, o.methods);
    d->m = std::move(a.m);
    d->grid = std::move(a.tempo.grid);
    d->tempo_description = a.tempo.source.description;
    loaded.push_back(std::move(d));
  }

  std::vector<view_dancer> dancers;
  for (std::size_t i = 0; i < loaded.size(); ++i) {
    view_dancer v;
    v.name = std::filesystem::path(o.paths[i]).stem().string();
    v.source_motion = &loaded[i]->m;
    v.grid = &loaded[i]->grid;
    v.segments = &loaded[i]->seg;
    v.tempo_source = loaded[i]->tempo_description;
    v.joints = mapping;
    dancers.push_back(std::move(v));
  }
  std::unique_ptr<view_audio> audio;
  if (!o.tempo.audio_path.empty()) {
    audio = std::make_unique<view_audio>(unwrap(read_view_audio(o.tempo.audio_path, o.tempo.audio_offset_s)));
  }
  view_page_options po;
  po.title = o.title;
  po.generator = std::string("dancecut ") + version_string();
  const std::string page = unwrap(render_view_page(dancers, audio.get(), po));
  write_output(o.output, [&](std::ostream& out) { out << page; });
}

}  // namespace

void register_view(CLI::App& app) {
  auto o = std::make_shared<view_cli>();
  auto* sub = app.add_subcommand("view", "Write a self-contained HTML page: the dance in 3D with its counts and segments (--audio SONG "
                                    "is also embedded and played in sync: song time = capture time + --audio-offset)");
  sub->add_option("files", o->paths, "BVH files (several dancers are shown side by side on one timeline)")
      ->required()
      ->check(CLI::ExistingFile);
  add_tempo_options(*sub, o->tempo);
  add_method_options(*sub, o->methods);
  add_analysis_options(*sub, o->analysis);
  sub->add_option("--title", o->title, "Page title (default: the dancers' names)");
  sub->add_option("-o,--output", o->output, "The HTML file to write (atomically); - for standard output")->required();
  sub->callback([o] { run_view(*o); });
}

}  // namespace dancecut::cli
