// dancecut plot FILE.bvh [tempo options] [--method M] -o OUT.png|svg|pdf: one figure of the
// signals the segmentation rules see and the boundaries they made, on the music's counts
// (docs/cli/plot.md, docs/plot.md).
#include <iostream>
#include <memory>

#include "common.h"
#include "options.h"
#include "dancecut/bvh/reader.h"
#include "dancecut/features/feature_set.h"
#include "dancecut/plot/dance_plot.h"
#include "dancecut/plot/figure.h"
#include "dancecut/segment/segmentation.h"
#include "segments_option.h"
#include "tempo_options.h"

namespace dancecut::cli {

namespace {

struct plot_cli {
  std::string path;
  std::string output;
  tempo_options tempo;
  analysis_options analysis;
  method_options methods;
  dance_plot_options plot;
  std::string segments_path;
  bool quiet = false;
};

void run_plot(const plot_cli& o) {
  // Check the output name first: a typo in the extension should not cost a full analysis.
  (void)unwrap(image_format_from_path(o.output));
  (void)parse_method(o.methods.method_name);  // a bad name fails before the analysis
  const segmented_dance given = analyse_and_segment(o.path, o.analysis, o.tempo, o.methods, o.segments_path);
  const analysed_dance& d = given.dance;
  const segmentation& s = given.seg;
  const feature_set& f = d.features;
  const resolved_tempo& tempo = d.tempo;
  const figure fig = unwrap(dance_figure(f, &tempo.grid, &s, o.plot));
  check(write_figure(o.output, fig));
  if (!o.quiet) {
    const auto lay = unwrap(layout_figure(fig));
    std::cerr << "dancecut plot: wrote " << o.output << " (" << lay.width_px << " x " << lay.height_px << ", "
              << lay.rows.size() << (lay.rows.size() == 1 ? " row" : " rows") << ", " << s.boundaries.size()
              << " boundaries)\n";
  }
}

}  // namespace

void register_plot(CLI::App& app) {
  auto o = std::make_shared<plot_cli>();
  auto* sub = app.add_subcommand(
      "plot", "Draw the features and the boundaries on the counts: one PNG, SVG or PDF figure");
  sub->add_option("file", o->path, "Motion file: BVH, FBX, glTF, Collada, or VMD with --model")->required();
  add_tempo_options(*sub, o->tempo);
  add_method_options(*sub, o->methods);
  add_analysis_options(*sub, o->analysis);
  add_segments_option(*sub, o->segments_path);
  sub->add_option("-o,--output", o->output,
                  "Output image: .png, .svg or .pdf (chosen by the extension); written atomically")
      ->required();
  add_number(*sub, "--width", o->plot.width_px, {400.0, 20000.0, "px"}, "Image width in pixels (points for SVG/PDF)");
  add_number(*sub, "--count-px", o->plot.min_count_px, {4.0, 400.0, "px"},
             "Narrowest width of one count in pixels; each row holds as many whole phrases as fit");
  sub->add_option("--title", o->plot.title, "Figure title (default: the file name)");
  sub->add_flag("-q,--quiet", o->quiet, "Do not report the written file on standard error");
  sub->callback([o] { run_plot(*o); });
}

}  // namespace dancecut::cli
