// dancecut compose TAKE.bvh... (--bpm B --counts N [--start S] | --audio SONG) -o new.bvh: a new
// dance from the takes' units, on the target's counts (include/dancecut/compose/compose.h,
// docs/compose.md).
#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>

#include "common.h"
#include "dancecut/audio/audio_file.h"
#include "dancecut/bvh/reader.h"
#include "dancecut/bvh/writer.h"
#include "dancecut/compose/compose.h"
#include "dancecut/compose/song_phrases.h"
#include "dancecut/core/atomic_file.h"
#include "dancecut/core/content_hash.h"
#include "dancecut/core/format.h"
#include "dancecut/io/motion_file.h"
#include "dancecut/library/library_db.h"
#include "dancecut/tempo/rhythm.h"
#include "dancecut/view/report.h"
#include "library_pipeline.h"
#include "options.h"
#include "tempo_options.h"

namespace dancecut::cli {

namespace {

struct compose_cli {
  std::vector<std::string> takes;
  std::string db;                     // --db: draw the units from this library
  std::vector<std::string> db_takes;  // --take: only these of the library's takes (ids or paths)
  std::string output;
  std::string plan;
  std::string audio;
  bool naive = false;
  bool no_mirror = false;
  bool no_hold_contact_edges = false;
  bool no_keep_slide_speed = false;
  bool no_takeoff_on_lift = false;
  bool repeat_structure = false;
  phrase_repeat_options repeats;
  std::string view;
  bool quiet = false;
  tempo_options take_tempo;  // how each take's counts are found (as for segment)
  analysis_options analysis;
  method_options methods;
  compose_options options;
  std::vector<std::size_t> exclude;
  int counts = 32;
  int alternatives = 1;
  int beam = 64;
  std::optional<double> fps;
};

std::string alternative_path(const std::string& path, std::size_t i) {
  if (i == 0) return path;
  std::filesystem::path p(path);
  return (p.parent_path() / (p.stem().string() + "." + std::to_string(i + 1) + p.extension().string())).string();
}

// The library's takes as compose's: each take's file read again (refused when it changed since it
// was indexed), its count grid and segments from the rows. `exclude` receives the compose unit
// ids of the --exclude-segment library ids.
std::vector<compose_take> library_takes(const compose_cli& o, std::vector<std::size_t>& exclude) {
  const library_db db = unwrap(library_db::open(o.db, library_db::mode::read_only));
  std::vector<take_record> chosen;
  if (o.db_takes.empty()) {
    for (take_record& t : unwrap(db.takes()))
      if (t.status == "ok") chosen.push_back(std::move(t));
  } else {
    for (const std::string& k : o.db_takes) {
      take_record r = find_take(db, k);
      if (r.status != "ok") die_usage(o.db + ": take " + k + " failed when indexed: " + r.error);
      chosen.push_back(std::move(r));
    }
  }
  if (chosen.empty())
    die_usage(o.db + " holds no take that was indexed successfully; run dancecut index first");
  std::vector<compose_take> out;
  for (const take_record& t : chosen) {
    if (t.count_times.size() < 2)
      die_usage(t.path +
                ": the library holds no count grid for it (written by an older dancecut); index it again");
    const std::string bytes = read_whole_file(t.path);
    if (!content_hash_matches(t.content_hash, bytes))
      die_usage(t.path + ": the file changed since it was indexed into " + o.db + "; index it again first");
    compose_take c;
    c.name = t.path;
    c.dance = motion_from_bytes(t.path, bytes);  // as index read it
    c.grid = unwrap_in(count_grid::from_beats(t.count_times, c.dance.frame_time_s, c.dance.num_frames,
                                              t.phrase_length, t.phrase_offset),
                       t.path);
    for (const segment_record& r : unwrap(db.segments_of(t.id, false))) {
      segment_span sp;
      sp.start_count = static_cast<std::size_t>(r.start_count);
      sp.end_count = static_cast<std::size_t>(r.end_count);
      sp.start_frame = r.start_frame;
      sp.end_frame = r.end_frame;
      sp.start_s = r.start_s;
      sp.end_s = r.end_s;
      for (std::size_t x : o.exclude)
        if (static_cast<std::int64_t>(x) == r.id)
          exclude.push_back(compose_unit_id(out.size(), c.segments.size()));
      c.segments.push_back(sp);
      c.library_ids.push_back(r.id);
    }
    out.push_back(std::move(c));
  }
  return out;
}

// The viewer page of a composed dance: the dance, its target counts, its units as the timeline's
// blocks (each named by its take, segment and mirror), and the song when there is one (read
// once for all the alternatives' pages).
void write_compose_view(const std::string& path, const composed_dance& d, std::span<const compose_take> takes,
                        const view_audio* song) {
  const count_grid grid =
      unwrap(count_grid::from_beats(d.count_times_s, d.dance.frame_time_s, d.dance.num_frames, 8, 0));
  segmentation units;
  for (const compose_slot& s : d.slots) {
    segment_span sp;
    sp.start_count = s.target_first_count;
    sp.end_count = s.target_first_count + s.num_counts;
    sp.start_frame = s.target_first_frame;
    sp.end_frame = s.target_end_frame;
    sp.start_s = d.count_times_s[sp.start_count];
    sp.end_s = d.count_times_s[std::min(sp.end_count, d.count_times_s.size() - 1)];
    units.segments.push_back(sp);
  }
  std::vector<std::string> labels;
  for (const compose_slot& s : d.slots) {
    std::string name =
        s.take < takes.size() ? std::filesystem::path(takes[s.take].name).stem().string() : "?";
    name += " #" + std::to_string(s.segment);
    if (s.take < takes.size() && s.segment < takes[s.take].library_ids.size())
      name = "segment " + std::to_string(takes[s.take].library_ids[s.segment]) + " (" + name + ")";
    if (s.mirrored) name += ", mirrored";
    if (s.repeats_phrase >= 0) name += ", repeats phrase " + std::to_string(s.repeats_phrase + 1);
    labels.push_back(std::move(name));
  }
  view_dancer v;
  v.name = "composed";
  v.source_motion = &d.dance;
  v.grid = &grid;
  v.segments = &units;
  v.segment_labels = labels;
  v.tempo_source = "target " + format_significant(d.options.bpm, 6) + " BPM";
  view_page_options po;
  po.title = "dancecut compose: " + std::filesystem::path(path).stem().string();
  po.generator = std::string("dancecut ") + version_string() + " compose";
  const std::string page = unwrap(render_view_page(std::span<const view_dancer>(&v, 1), song, po));
  write_output(path, [&](std::ostream& out) { out << page; });
}

void run_compose(compose_cli& o) {
  if (o.output.empty()) die_usage("compose needs -o OUT.bvh");
  if (!o.audio.empty()) {
    rhythm_options ro;
    const audio_clip song = unwrap(read_audio(o.audio));  // decoded once: the tempo and the repeats
    const rhythm_estimate e = unwrap(estimate_rhythm_from_audio(song, ro));
    o.options.bpm = std::round(e.bpm * 100.0) / 100.0;
    o.options.start_s = e.count0_s;
    const std::size_t beats = e.beat_times_s.size() > 0 ? e.beat_times_s.size() - 1 : 0;
    o.options.counts = beats / 8 * 8;
    if (o.options.counts == 0) die_usage(o.audio + ": the song holds less than one 8-count phrase after count 0");
    if (o.repeat_structure) {
      o.options.repeat_of =
          unwrap_in(find_repeated_phrases(song, e.beat_times_s, o.options.counts / 8, o.repeats), o.audio);
      o.options.repeat_min_correlation = o.repeats.min_correlation;
    }
  } else if (o.repeat_structure) {
    die_usage("--repeat-structure finds the song's repeated phrases: give --song too");
  }
  o.options.mirror = !o.no_mirror;
  o.options.hold_contact_edges = !o.no_hold_contact_edges;
  o.options.keep_slide_speed = !o.no_keep_slide_speed;
  o.options.takeoff_on_lift = !o.no_takeoff_on_lift;
  if (o.db.empty()) o.options.exclude = o.exclude;  // with --db: library segment ids, mapped below
  if (o.audio.empty()) o.options.counts = static_cast<std::size_t>(o.counts);
  o.options.alternatives = static_cast<std::size_t>(o.alternatives);
  o.options.beam = static_cast<std::size_t>(o.beam);
  if (o.fps) o.options.fps = *o.fps;
  check(o.options.validate());
  if (o.db.empty() == o.takes.empty())
    die_usage(o.db.empty() ? "compose needs the units: BVH takes, or --db library.sqlite"
                           : "give the units by takes or by --db, not both");
  if (!o.db_takes.empty() && o.db.empty()) die_usage("--take chooses among a library's takes; give --db too");
  std::vector<compose_take> takes;
  if (!o.db.empty()) takes = library_takes(o, o.options.exclude);
  for (const std::string& path : o.takes) {
    analysed_dance d = analyse_dance(path, o.analysis, o.take_tempo);
    const segmentation s = segment_dance(d, o.methods);
    compose_take t;
    t.name = path;
    t.grid = d.tempo.grid;
    t.segments = s.segments;
    t.dance = std::move(d.m);
    takes.push_back(std::move(t));
  }
  std::unique_ptr<view_audio> view_song;
  if (!o.view.empty() && !o.audio.empty())
    view_song = std::make_unique<view_audio>(unwrap(read_view_audio(o.audio, 0.0)));
  std::vector<composed_dance> dances;
  if (o.naive) dances.push_back(unwrap(compose_naive(takes, o.options)));
  else dances = unwrap(compose_dances(takes, o.options));
  for (std::size_t i = 0; i < dances.size(); ++i) {
    const composed_dance& d = dances[i];
    const std::string out = alternative_path(o.output, i);
    check(write_bvh_file(out, d.dance, frame_range{0, d.dance.num_frames}));
    if (!o.plan.empty()) {
      write_output(alternative_path(o.plan, i), [&](std::ostream& s) { s << composed_plan_json(d, takes) << "\n"; });
    }
    if (!o.view.empty()) write_compose_view(alternative_path(o.view, i), d, takes, view_song.get());
    if (!o.quiet) {
      std::cerr << "dancecut compose: " << out << ": " << d.slots.size() << " units, " << o.options.counts << " counts at "
                << o.options.bpm << " BPM from " << o.options.start_s << " s, join cost " << d.total_cost << "\n";
      for (const std::string& n : d.notes) std::cerr << "  note: " << n << "\n";
    }
  }
}

}  // namespace

void register_compose(CLI::App& app) {
  auto o = std::make_shared<compose_cli>();
  auto* sub = app.add_subcommand("compose", "Compose a new dance from the takes' units on a target's counts");
  sub->add_option("takes", o->takes, "BVH takes to draw units from (segmented as by segment); or --db");
  sub->add_option("--db", o->db,
                  "Draw the units from this library (dancecut index) instead of segmenting takes");
  sub->add_option("--take", o->db_takes, "With --db: only these takes (ids or paths, as library list shows)");
  sub->add_option("-o,--output", o->output, "BVH file to write (alternatives: OUT.2.bvh, ...)")->required();
  sub->add_option("--plan", o->plan, "Also write the plan as JSON (docs/formats/compose-plan.md)");
  sub->add_option("--song", o->audio, "Target song: its tempo, count 0 and whole phrases (instead of --target-bpm/--counts)");
  // Ranges: compose_options::validate's (include/dancecut/compose/compose.h).
  add_number(*sub, "--target-bpm", o->options.bpm, {30.0, 300.0, "BPM"}, "Target tempo");
  add_whole(*sub, "--counts", o->counts, 8, 800000, "counts", "Target length in counts, a multiple of 8");
  add_number(*sub, "--target-start", o->options.start_s, {0.0, 60.0, "s"}, "Time of the target's count 0");
  add_number(*sub, "--out-fps", o->fps, {1.0, 480.0, "fps"}, "Output frame rate (default: the first take's)");
  add_whole(*sub, "--seed", o->options.seed, std::uint64_t{0}, ~std::uint64_t{0}, "", "The same seed gives the same dance");
  add_whole(*sub, "--alternatives", o->alternatives, 1, 100, "dances", "Write this many different dances, best first");
  add_number(*sub, "--variety", o->options.variety, {0.0, 1e6, ""}, "Cost of each reuse of a unit within the dance");
  add_number(*sub, "--velocity-weight", o->options.velocity_weight, {0.0, 1e3, "s^2"},
             "Weight of the velocity difference in a join's cost (0: poses only)");
  sub->add_flag("--variety-both-sides", o->options.variety_both_sides,
                "A unit and its mirror image are one unit to --variety (danced on both sides, danced twice)");
  add_number(*sub, "--same-movement", o->options.same_movement_height, {0.0, 1.0, "body heights"},
             "Units whose poses at every count lie this close (RMS) are one movement, never twice in a row "
             "(0: every unit its own)");
  add_number(
      *sub, "--closing-hold", o->options.closing_hold_s, {0.0, 60.0, "s"},
      "Leave out the units after a take's closing pose: its last hold this long in its last quarter (0: "
      "keep them)");
  add_number(*sub, "--lead-in", o->options.lead_in_beats, {0.0, 8.0, "beats"},
             "Before count 0, this much of the first unit's own lead into its first count");
  add_number(*sub, "--blend", o->options.blend_beats, {0.0, 2.0, "beats"},
             "Shortest join transition (centred on the join)");
  add_number(*sub, "--blend-max", o->options.blend_max_beats, {0.0, 2.0, "beats"},
             "Longest join transition: each join takes the shortest whose jerk meets --seam-jerk-target");
  add_number(*sub, "--accent-blend-max", o->options.accent_blend_max_beats, {0.0, 2.0, "beats"},
             "Longest transition through the units' own pose on the count (0: --blend-max)");
  add_number(*sub, "--motion-beat-shift", o->options.motion_beat_shift_beats, {0.0, 0.5, "beats"},
             "Retime a unit's count onto its own kinematic beat within this much of it (0: its count grid)");
  add_number(*sub, "--motion-beat-max-slowdown", o->options.motion_beat_max_slowdown, {0.0, 1.0, "share"},
             "Leave a motion beat out when it lengthens a count interval by more than this share");
  add_number(*sub, "--swing-slowdown-share", o->options.swing_slowdown_share, {0.0, 1.0, "share"},
             "Slowed down, the frames with a toe off the floor take this share of the stance's slow-down (1: "
             "alike)");
  sub->add_flag(
      "--no-hold-contact-edges", o->no_hold_contact_edges,
      "Leave the toes the dance's contact rules find planted, but its units had in the air, as retimed");
  sub->add_flag(
      "--no-takeoff-on-lift", o->no_takeoff_on_lift,
      "Read the toes' contacts with the segmentation's rules, not the score's (a planted toe rising "
      "over the lift height stays planted until its speed-up passes the take-off threshold)");
  add_number(*sub, "--contact-ease", o->options.contact_ease_beats, {0.0, 2.0, "beats"},
             "Ease a toe's travel into and out of every contact the dance's contact rules see over this long "
             "(0: off)");
  sub->add_flag(
      "--no-keep-slide-speed", o->no_keep_slide_speed,
      "A unit played faster than its take slides its planted toes faster too (default: at its take's "
      "speed)");
  add_number(
      *sub, "--seam-jerk-target", o->options.seam_jerk_target, {1e-3, 1e3, "ratio"},
      "A transition's mean joint jerk (toes held) at most this times the units' own: the lower of theirs "
      "within a beat of it and their mean over the dance");
  add_number(*sub, "--foot-release", o->options.foot_release_beats, {0.0, 2.0, "beats"},
             "A toe held through a join's transition is handed back to its unit over this long");
  add_number(*sub, "--foot-hold-max-speed", o->options.foot_hold_max_speed, {0.0, 1e3, "leg/s"},
             "A toe held through a transition stays held while its unit keeps it planted and its own toe is "
             "slower than this (0: handed back right after the transition)");
  add_number(*sub, "--continuation-cost", o->options.continuation_cost, {0.0, 1e6, ""},
             "Cost of playing on into the unit that followed in the same take (0: replaying is free)");
  add_number(
      *sub, "--rhythm-weight", o->options.rhythm_weight, {0.0, 1e6, ""},
      "Cost per count of a unit's own motion off its counts (1 - its Beat Align Score), in median joins "
      "of the library (0: off)");
  add_whole(*sub, "--beam", o->beam, 1, 100000, "states", "States kept per count in the search");
  sub->add_option("--exclude-segment", o->exclude,
                  "Units never to use: unit ids from a plan, or with --db the library's segment ids");
  sub->add_flag("--naive", o->naive, "The baseline: random units, hard cuts, no alignment, no retiming");
  sub->add_flag("--no-mirror", o->no_mirror, "Leave out the units' left-right mirror images");
  sub->add_flag("--repeat-structure", o->repeat_structure,
                "Where the song repeats a phrase, repeat the unit sequence too (needs --song)");
  add_number(*sub, "--repeat-correlation", o->repeats.min_correlation, {0.0, 1.0, "", true},
             "Phrase descriptors correlated at least this much are a repeat (with --repeat-structure)");
  sub->add_option("--view", o->view, "Also write the viewer page: the dance, the song, its units as blocks");
  sub->add_flag("-q,--quiet", o->quiet, "Print nothing on success");
  add_tempo_options(*sub, o->take_tempo);
  add_analysis_options(*sub, o->analysis);
  add_method_options(*sub, o->methods);
  sub->callback([o] { run_compose(*o); });
}

}  // namespace dancecut::cli
