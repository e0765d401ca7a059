// dancecut library list|show|export --db library.sqlite [--take T] [--segment ID -o clip.bvh]
// [--reroot]: what a library holds, one take's segments, one unit written as a BVH clip
// (docs/formats/library-sqlite.md, docs/cli.md).
#include <cstdio>
#include <iostream>
#include <limits>
#include <memory>
#include <nlohmann/json.hpp>

#include "common.h"
#include "dancecut/bvh/reader.h"
#include "dancecut/bvh/writer.h"
#include "dancecut/core/content_hash.h"
#include "dancecut/export/clips.h"
#include "dancecut/library/library_db.h"
#include "library_pipeline.h"
#include "options.h"

namespace dancecut::cli {

namespace {

struct library_cli {
  std::string action;
  std::string db;
  std::string take;
  std::optional<std::int64_t> segment;
  std::string output;
  std::string format;
  bool reroot = false;
};

void run_list(const library_cli& o, const library_db& db, bool json) {
  const std::vector<take_record> takes = unwrap(db.takes());
  const library_db::totals tot = unwrap(db.count());
  nlohmann::ordered_json arr = nlohmann::ordered_json::array();
  if (!json) {
    std::printf("%s: %lld takes (%lld failed), %lld units, %.2f h of motion\n", o.db.c_str(),
                static_cast<long long>(tot.takes_ok + tot.takes_failed),
                static_cast<long long>(tot.takes_failed), static_cast<long long>(tot.segments), tot.hours);
  }
  for (const take_record& t : takes) {
    const std::size_t n = t.status == "ok" ? unwrap(db.segments_of(t.id, false)).size() : 0;
    if (json) {
      arr.push_back({{"id", t.id},
                     {"path", t.path},
                     {"status", t.status},
                     {"error", t.error},
                     {"units", n},
                     {"duration_s", t.duration_s},
                     {"fps", t.fps},
                     {"bpm", t.bpm},
                     {"tempo_source", t.tempo_source},
                     {"cut_source", t.cut_source}});
    } else if (t.status == "ok") {
      std::printf("%5lld  %s  %zu units  %.1f s  %.0f fps  %.1f BPM (%s)%s\n", static_cast<long long>(t.id),
                  t.path.c_str(), n, t.duration_s, t.fps, t.bpm, t.tempo_source.c_str(),
                  t.cut_source == k_cut_automatic ? "" : ("  cut " + t.cut_source).c_str());
    } else {
      std::printf("%5lld  %s  FAILED: %s\n", static_cast<long long>(t.id), t.path.c_str(), t.error.c_str());
    }
  }
  if (json) {
    nlohmann::ordered_json j;
    j["format"] = "dancecut-library-list";
    j["version"] = 1;
    j["takes"] = arr;
    j["units"] = tot.segments;
    j["hours"] = tot.hours;
    std::cout << j.dump(2) << "\n";
  }
}

void run_show(const library_cli& o, const library_db& db, bool json) {
  if (o.take.empty()) die_usage("library show needs --take T (an id or a path from `dancecut library list`)");
  const take_record t = find_take(db, o.take);
  const std::vector<segment_record> segs = unwrap(db.segments_of(t.id, false));
  if (json) {
    nlohmann::ordered_json arr = nlohmann::ordered_json::array();
    for (const segment_record& s : segs) {
      const unit_descriptor& u = s.descriptor;
      arr.push_back({{"segment", s.id},
                     {"position", s.position},
                     {"start_label", s.start_label},
                     {"end_label", s.end_label},
                     {"start_frame", s.start_frame},
                     {"end_frame", s.end_frame},
                     {"start_s", s.start_s},
                     {"end_s", s.end_s},
                     {"counts", u.counts},
                     {"cues", s.cues},
                     {"score", s.score},
                     {"bpm", u.bpm},
                     {"symmetric_share", u.symmetric_share},
                     {"left_feet", u.left_feet},
                     {"right_feet", u.right_feet},
                     {"steps_per_count", u.steps_per_count},
                     {"energy", u.energy},
                     {"travel", u.travel},
                     {"turn_deg", u.turn_deg},
                     {"level", u.level}});
    }
    nlohmann::ordered_json j;
    j["format"] = "dancecut-library-take";
    j["version"] = 1;
    j["take"] = {{"id", t.id},
                 {"path", t.path},
                 {"status", t.status},
                 {"error", t.error},
                 {"frames", t.frames},
                 {"fps", t.fps},
                 {"bpm", t.bpm},
                 {"tempo", t.tempo_description},
                 {"cut_source", t.cut_source}};
    j["segments"] = arr;
    std::cout << j.dump(2) << "\n";
    return;
  }
  std::printf("take %lld: %s (%s)%s\n", static_cast<long long>(t.id), t.path.c_str(),
              t.status == "ok" ? t.tempo_description.c_str() : ("FAILED: " + t.error).c_str(),
              t.cut_source == k_cut_automatic ? "" : ("; cut " + t.cut_source + " by file").c_str());
  for (const segment_record& s : segs) {
    const unit_descriptor& u = s.descriptor;
    std::printf(
        "  segment %-6lld %s-%s  %d counts  sym %.2f  feet L %s R %s  travel %.2f  turn %+.0f deg  %s\n",
        static_cast<long long>(s.id), s.start_label.c_str(), s.end_label.c_str(), u.counts, u.symmetric_share,
        u.left_feet.c_str(), u.right_feet.c_str(), u.travel, u.turn_deg, s.cues.c_str());
  }
}

void run_export(const library_cli& o, const library_db& db) {
  if (!o.segment || o.output.empty()) die_usage("library export needs --segment ID and -o clip.bvh");
  const std::optional<segment_record> s = unwrap(db.segment_by_id(*o.segment, false));
  if (!s) die_usage("the library has no segment " + std::to_string(*o.segment));
  const take_record t = *unwrap(db.take_by_id(s->take_id));
  const std::string bytes = read_whole_file(t.path);
  if (!content_hash_matches(t.content_hash, bytes))
    die(make_error(error_code::value,
                   t.path + ": the file changed since it was indexed; index it again first"));
  const motion m = unwrap(parse_bvh(bytes, t.path));
  clip c;
  c.number = static_cast<std::size_t>(s->position) + 1;
  c.file_name = o.output;
  c.start_count = static_cast<std::size_t>(s->start_count);
  c.end_count = static_cast<std::size_t>(s->end_count);
  c.source_frames = {static_cast<std::size_t>(s->start_frame), static_cast<std::size_t>(s->end_frame) + 1};
  clip_options co;
  co.reroot = o.reroot;
  const motion out = unwrap(extract_clip(m, c, co));
  check(write_bvh_file(o.output, out, {0, out.num_frames}));
  std::cout << "wrote " << o.output << ": segment " << s->id << " of " << t.path << ", " << s->start_label
            << "-" << s->end_label << ", frames " << s->start_frame << "-" << s->end_frame << " ("
            << out.num_frames << " frames)\n";
}

void run_library(const library_cli& o) {
  const std::string format = o.format.empty() ? std::string("text") : o.format;
  if (format != "text" && format != "json")
    die_usage("unknown --format \"" + format + "\"; expected text or json");
  const library_db db = unwrap(library_db::open(o.db, library_db::mode::read_only));
  if (o.action == "list")
    run_list(o, db, format == "json");
  else if (o.action == "show")
    run_show(o, db, format == "json");
  else if (o.action == "export")
    run_export(o, db);
  else
    die_usage("unknown library action \"" + o.action + "\"; expected list, show or export");
}

}  // namespace

void register_library(CLI::App& app) {
  auto o = std::make_shared<library_cli>();
  auto* sub =
      app.add_subcommand("library", "What a library holds: list its takes, show one, export a unit as BVH");
  sub->add_option("action", o->action, "list, show or export")->required();
  sub->add_option("--db", o->db, "The library file (dancecut index)")->required();
  sub->add_option("--take", o->take, "show: the take (id or path)");
  add_whole(*sub, "--segment", o->segment, 1, std::numeric_limits<std::int64_t>::max(), "",
            "export: the unit's segment id");
  sub->add_option("-o,--output", o->output, "export: the BVH file to write (atomically)");
  sub->add_flag("--reroot", o->reroot,
                "export: move the clip to the origin facing forward at its first frame");
  sub->add_option("--format", o->format, "list and show: text (default) or json");
  sub->callback([o] { run_library(*o); });
}

}  // namespace dancecut::cli
