// dancecut search --db library.sqlite (--like CLIP.bvh | --segment ID) [--counts N]
// [--symmetric | --asymmetric] [--steps-per-count MIN:MAX] [--travel MIN:MAX] [--mirror]
// [--limit K] [--format text|json]: the library's units nearest a query unit
// (docs/formats/library-sqlite.md "Search", docs/cli.md).
#include <chrono>
#include <cstdio>
#include <iostream>
#include <limits>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>

#include "common.h"
#include "dancecut/library/library_db.h"
#include "dancecut/library/search.h"
#include "library_pipeline.h"
#include "options.h"

namespace dancecut::cli {

namespace {

struct search_cli {
  std::string db;
  std::string like;
  std::optional<std::int64_t> segment;
  std::optional<std::int64_t> counts;
  bool symmetric = false, asymmetric = false;
  std::string steps, travel;
  bool mirror = false;
  bool other_takes = false;
  int limit = 10;
  std::string format;
  take_options take;
};

// "MIN:MAX" with either side optional ("2:", ":0.5").
void parse_range(const std::string& text, const char* option, std::optional<double>& lo,
                 std::optional<double>& hi) {
  if (text.empty()) return;
  const auto colon = text.find(':');
  const auto bad = [&]() {
    die_usage(std::string(option) + " must be MIN:MAX (either may be left out, e.g. 1:2 or 0.5:), found \"" +
              text + "\"");
  };
  if (colon == std::string::npos) bad();
  const auto num = [&](const std::string& s, std::optional<double>& out) {
    if (s.empty()) return;
    char* end = nullptr;
    const double v = std::strtod(s.c_str(), &end);
    if (end == s.c_str() || *end != '\0' || !std::isfinite(v)) bad();
    out = v;
  };
  num(text.substr(0, colon), lo);
  num(text.substr(colon + 1), hi);
  if (lo && hi && *lo > *hi) bad();
}

void run_search(search_cli& o) {
  if (o.like.empty() == !o.segment)
    die_usage("give the query: --like CLIP.bvh or --segment ID (one of them)");
  if (o.symmetric && o.asymmetric) die_usage("--symmetric and --asymmetric exclude each other");
  std::string format = o.format.empty() ? (stdout_is_terminal() ? "text" : "json") : o.format;
  if (format != "text" && format != "json")
    die_usage("unknown --format \"" + format + "\"; expected text or json");
  search_filters f;
  if (o.counts) f.counts = static_cast<int>(*o.counts);
  if (o.symmetric) f.symmetric = true;
  if (o.asymmetric) f.symmetric = false;
  parse_range(o.steps, "--steps-per-count", f.min_steps_per_count, f.max_steps_per_count);
  parse_range(o.travel, "--travel", f.min_travel, f.max_travel);
  f.mirror = o.mirror;
  f.limit = static_cast<std::size_t>(o.limit);

  const library_db db = unwrap(library_db::open(o.db, library_db::mode::read_only));
  unit_descriptor query;
  std::string query_name;
  if (o.segment) {
    std::optional<segment_record> s = unwrap(db.segment_by_id(*o.segment));
    if (!s)
      die_usage("the library has no segment " + std::to_string(*o.segment) +
                "; see `dancecut library list --db " + o.db + "`");
    query = std::move(s->descriptor);
    f.exclude_segment = s->id;
    if (o.other_takes) f.exclude_take = s->take_id;
    query_name = "segment " + std::to_string(*o.segment);
  } else {
    query = analyse_query(o.like, o.take);
    query_name = o.like;
  }
  const auto t0 = std::chrono::steady_clock::now();
  const unit_index index = unwrap(unit_index::load(db));
  const auto t1 = std::chrono::steady_clock::now();
  const std::vector<search_hit> hits = index.search(query, f, pose_lookup(db));
  const auto t2 = std::chrono::steady_clock::now();

  nlohmann::ordered_json out = nlohmann::ordered_json::array();
  std::ostringstream text;
  text << "query: " << query_name << " (" << query.counts << " counts at " << std::round(query.bpm * 10) / 10
       << " BPM), " << index.size() << " units searched\n";
  for (std::size_t i = 0; i < hits.size(); ++i) {
    const search_hit& h = hits[i];
    const std::optional<segment_record> s = unwrap(db.segment_by_id(h.segment_id, false));
    const std::optional<take_record> t = unwrap(db.take_by_id(h.take_id));
    if (!s || !t) continue;
    out.push_back({{"rank", i + 1},
                   {"segment", h.segment_id},
                   {"distance", h.distance},
                   {"mirrored", h.mirrored},
                   {"take", t->path},
                   {"take_id", h.take_id},
                   {"position", s->position},
                   {"start_label", s->start_label},
                   {"end_label", s->end_label},
                   {"start_frame", s->start_frame},
                   {"end_frame", s->end_frame},
                   {"start_s", s->start_s},
                   {"end_s", s->end_s},
                   {"counts", s->descriptor.counts},
                   {"bpm", s->descriptor.bpm},
                   {"symmetric_share", s->descriptor.symmetric_share},
                   {"steps_per_count", s->descriptor.steps_per_count},
                   {"travel", s->descriptor.travel}});
    char line[512];
    std::snprintf(line, sizeof line,
                  "%3zu. segment %-7lld %.3f%s  %s  %s-%s  %.2f-%.2f s  %d counts  %.1f BPM\n", i + 1,
                  static_cast<long long>(h.segment_id), h.distance, h.mirrored ? " (mirror)" : "",
                  t->path.c_str(), s->start_label.c_str(), s->end_label.c_str(), s->start_s, s->end_s,
                  s->descriptor.counts, s->descriptor.bpm);
    text << line;
  }
  if (format == "json") {
    nlohmann::ordered_json j;
    j["format"] = "dancecut-search";
    j["version"] = 1;
    j["query"] = query_name;
    j["query_counts"] = query.counts;
    j["units_searched"] = index.size();
    j["load_ms"] = std::chrono::duration<double, std::milli>(t1 - t0).count();
    j["search_ms"] = std::chrono::duration<double, std::milli>(t2 - t1).count();
    j["results"] = out;
    std::cout << j.dump(2) << "\n";
  } else {
    std::cout << text.str();
  }
}

}  // namespace

void register_search(CLI::App& app) {
  auto o = std::make_shared<search_cli>();
  auto* sub = app.add_subcommand("search", "Find the library's units nearest a clip or a stored unit");
  sub->add_option("--db", o->db, "The library file (dancecut index)")->required();
  sub->add_option("--like", o->like, "Query clip (BVH): analysed as one unit over its whole count grid");
  add_whole(*sub, "--segment", o->segment, 1, std::numeric_limits<std::int64_t>::max(), "",
            "Query: a unit of the library, by segment id");
  add_whole(*sub, "--counts", o->counts, 1, 1000, "counts",
            "Only units of N counts (default: the query's length)");
  sub->add_flag("--symmetric", o->symmetric, "Only units whose arms are symmetric at least half the time");
  sub->add_flag("--asymmetric", o->asymmetric, "Only units whose arms are symmetric less than half the time");
  sub->add_option("--steps-per-count", o->steps, "MIN:MAX landings per count (both feet)");
  sub->add_option("--travel", o->travel, "MIN:MAX hip travel over the unit, body heights");
  sub->add_flag("--mirror", o->mirror, "Also match the query's left-right mirror image");
  sub->add_flag("--other-takes", o->other_takes, "With --segment: leave out the query's own take");
  add_whole(*sub, "--limit", o->limit, 1, 100000, "units", "Number of results");
  sub->add_option("--format", o->format, "text or json (default: text on a terminal, json when piped)");
  add_tempo_options(*sub, o->take.tempo);
  add_analysis_options(*sub, o->take.analysis);
  sub->callback([o] { run_search(*o); });
}

}  // namespace dancecut::cli
