// dancecut cut FILE.bvh [tempo options] [--method M] -o DIR/ [--pad N] [--reroot]
// [--include-reference-pose]: each segment written as its own BVH clip plus index.json
// (docs/cli/cut.md, docs/clips.md).
#include <iostream>
#include <memory>
#include <string>

#include "common.h"
#include "options.h"
#include "dancecut/bvh/reader.h"
#include "dancecut/export/clips.h"
#include "dancecut/features/feature_set.h"
#include "dancecut/segment/report.h"
#include "dancecut/segment/segmentation.h"
#include "segments_option.h"
#include "tempo_options.h"

namespace dancecut::cli {

namespace {

struct cut_cli {
  std::string path;
  std::string output_dir;
  tempo_options tempo;
  analysis_options analysis;
  method_options methods;
  clip_options clips;
  std::string segments_path;
  std::int64_t pad = 0;  // --pad
  bool quiet = false;
  std::string format = "bvh";  // --format
};

void run_cut(cut_cli& o) {
  o.clips.pad_frames = static_cast<std::size_t>(o.pad);
  if (o.format != "bvh" && o.format != "gltf" && o.format != "vmd") {
    die_usage("--format is \"" + o.format + "\"; expected bvh, gltf or vmd");
  }
  o.clips.format = o.format == "gltf"  ? motion_format::gltf
                   : o.format == "vmd" ? motion_format::vmd
                                       : motion_format::bvh;
  (void)parse_method(o.methods.method_name);  // a bad name fails before the analysis
  const segmented_dance given = analyse_and_segment(o.path, o.analysis, o.tempo, o.methods, o.segments_path);
  const analysed_dance& d = given.dance;
  const segmentation& s = given.seg;
  const motion& m = d.m;
  const resolved_tempo& tempo = d.tempo;
  o.clips.joints = d.mapping_or_null();
  clip_source_info info;
  info.path = o.path;
  info.tempo_source = tempo.source.description;
  info.generator = std::string("dancecut ") + version_string() + " cut";
  // The same parameter block as `dancecut segment --format json`, so every threshold used is on record.
  info.parameters_json = given.parameters_json;
  const std::vector<clip> written = unwrap(write_clips(o.output_dir, m, tempo.grid, s, o.clips, info));
  if (!o.quiet) {
    std::cout << "wrote " << written.size() << " clips and index.json to " << o.output_dir << " ("
              << tempo.source.description
              << (given.given ? std::string() : ", method " + std::string(method_name(s.which))) << ")\n";
    for (const clip& c : written) {
      std::cout << "  " << c.file_name << "  " << c.start_label << "-" << c.end_label << "  frames "
                << c.source_frames.begin << "-" << c.source_frames.end - 1 << "  " << c.num_frames
                << " frames\n";
    }
  }
}

}  // namespace

void register_cut(CLI::App& app) {
  auto o = std::make_shared<cut_cli>();
  auto* sub = app.add_subcommand("cut", "Write each segment as its own BVH clip, plus index.json");
  sub->add_option("file", o->path, "Motion file: BVH, FBX, glTF, Collada, or VMD with --model")
      ->required()
      ->check(CLI::ExistingFile);
  add_tempo_options(*sub, o->tempo);
  add_method_options(*sub, o->methods);
  add_analysis_options(*sub, o->analysis);
  add_segments_option(*sub, o->segments_path);
  // Here --include-reference-pose means: keep the T-pose frame in every clip. The analysis always
  // leaves it out, as `segment` does by default, so the cut matches `dancecut segment`.
  if (CLI::Option* shared = sub->get_option_no_throw("--include-reference-pose")) sub->remove_option(shared);
  sub->add_option("-o,--output", o->output_dir, "Folder for the clips and index.json (created if missing)")->required();
  add_whole(*sub, "--pad", o->pad, 0, 100000, "frames", "Frames added on each side of every clip, for blending (clamped to the motion)");
  sub->add_flag("--reroot", o->clips.reroot,
                "Move each clip to the origin facing +Z (Y up) at its first frame, so clips can be chained");
  sub->add_flag("--include-reference-pose", o->clips.include_reference_pose,
                "Keep the leading reference pose (T-pose) frame as frame 0 of every clip");
  sub->add_option("--format", o->format,
                  "Clip files: bvh, gltf (glTF 2.0 binary .glb, the source skeleton) or vmd (MMD motion, for "
                  "a VMD input)")
      ->default_val("bvh");
  sub->add_flag("-q,--quiet", o->quiet, "Print nothing on success");
  sub->callback([o] { run_cut(*o); });
}

}  // namespace dancecut::cli
