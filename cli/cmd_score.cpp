// dancecut score FILE.bvh [tempo options] [--joins FILE] [--format text|json] [-o OUT]: the quality
// scores of a dance (Beat Align Score, EDGE's Physical Foot Contact, toe slide, seam jerk), the
// same for a composed dance and a captured take (include/dancecut/quality/dance_quality.h).
#include <iostream>
#include <memory>

#include "common.h"
#include "dancecut/quality/dance_quality.h"
#include "dancecut/segment/count_grid.h"
#include "options.h"
#include "tempo_options.h"

namespace dancecut::cli {

namespace {

struct score_cli {
  std::string path;
  std::string joins_path;
  std::string format = "text";
  std::string output;
  tempo_options tempo;
  quality_options quality;
  bool no_takeoff_on_lift = false;
};

void run_score(const score_cli& cli) {
  score_cli o = cli;
  if (o.no_takeoff_on_lift) o.quality.takeoff_on_lift = false;
  if (o.format != "text" && o.format != "json") die_usage("unknown --format \"" + o.format + "\"; expected text or json");
  check(o.quality.validate());
  const motion m = read_motion(o.path);
  const resolved_tempo tempo = resolve_tempo(o.tempo, m);
  std::vector<double> joins;
  if (!o.joins_path.empty()) joins = unwrap(read_beat_file(o.joins_path));
  const dance_quality q = unwrap(score_dance(m, tempo.grid.times_s(), joins, o.quality));
  write_output(o.output, [&](std::ostream& out) {
    if (o.format == "json") {
      out << dance_quality_json(q) << "\n";
      return;
    }
    out << o.path << ": " << q.duration_s << " s, tempo " << tempo.source.description << "\n"
        << "  beat align score     " << q.beat_align_score << " (over " << q.kinematic_beats_s.size()
        << " kinematic beats; over the " << q.music_beats << " music beats: " << q.beat_align_score_music << ")\n"
        << "  physical foot contact " << q.physical_foot_contact << " leg^2/s^2 (lower is better)\n"
        << "  toe slide            " << q.toe_slide_leg_per_s << " leg/s while planted\n";
    if (q.joins > 0)
      out << "  seam jerk ratio      " << q.seam_jerk_ratio << " (" << q.joins << " joins; 1 = joins look like the rest)\n";
  });
}

}  // namespace

void register_score(CLI::App& app) {
  auto o = std::make_shared<score_cli>();
  auto* sub = app.add_subcommand("score", "Score a dance: beat alignment, foot contact, toe slide, seams at joins");
  sub->add_option("file", o->path, "Motion file: BVH, FBX, glTF, Collada, or VMD with --model")->required();
  add_tempo_options(*sub, o->tempo);
  sub->add_option("--joins", o->joins_path, "Join times (one time in seconds per line, e.g. from compose's plan)");
  // A sigma or window over 10 s would span a whole dance's beats: nothing is left to measure.
  add_number(*sub, "--beat-sigma", o->quality.beat_sigma_s, {0.0, 10.0, "s", true}, "Beat Align Score sigma");
  add_number(*sub, "--join-window", o->quality.join_window_s, {0.0, 10.0, "s", true},
             "Frames within this many seconds of a join are at the join");
  sub->add_flag("--no-takeoff-on-lift", o->no_takeoff_on_lift,
                "Contacts by the paper's rules alone: a planted toe that rises over the lift height without the "
                "take-off acceleration stays planted (default: it has taken off; docs/quality.md)");
  sub->add_option("--format", o->format, "text or json")->default_val("text");
  sub->add_option("-o,--output", o->output, "Output file (default: standard output); written atomically");
  sub->callback([o] { run_score(*o); });
}

}  // namespace dancecut::cli
