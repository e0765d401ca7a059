// dancecut synth -o OUT.bvh: a synthetic dancer with known choreography boundaries, on the
// Perfume-like skeleton (docs/cli/synth.md, docs/synth.md).
#include <filesystem>
#include <iostream>
#include <memory>

#include <nlohmann/json.hpp>

#include "common.h"
#include "options.h"
#include "dancecut/bvh/writer.h"
#include "dancecut/core/atomic_file.h"
#include "dancecut/synth/dancer.h"

namespace dancecut::cli {

namespace {

struct synth_cli {
  std::string output;
  std::string truth;
  std::string truth_times;
  std::string beats;
  std::string plan;
  bool no_t_pose = false;
  bool quiet = false;
  std::string moves = "classic";
  synth_options options;
};

std::string plan_json(const synth_dance& d, const synth_options& o) {
  nlohmann::ordered_json j;
  j["format"] = "dancecut-synth-plan";
  j["version"] = 1;
  j["parameters"] = {{"bpm", o.bpm},
                     {"fps", o.fps},
                     {"start_s", o.start_s},
                     {"t_pose", o.t_pose},
                     {"phrases", o.choreography.num_phrases},
                     {"seed", o.choreography.seed},
                     {"symmetry_switch_probability", o.choreography.symmetry_switch_probability},
                     {"rhythm_change_probability", o.choreography.rhythm_change_probability},
                     {"moves", std::string(move_family_name(o.choreography.family))},
                     {"jitter_deg", o.jitter_deg},
                     {"wobble_beats", o.wobble_beats},
                     {"behind_beat_s", o.behind_beat_s}};
  j["frames"] = d.dance.num_frames;
  j["counts"] = d.plan.num_counts;
  auto units = nlohmann::ordered_json::array();
  for (const synth_unit& u : d.plan.units) {
    units.push_back({{"first_count", u.first_count},
                     {"num_counts", u.num_counts},
                     {"start_s", d.count_times_s[static_cast<std::size_t>(u.first_count)]},
                     {"arms", std::string(arm_pattern_name(u.arms))},
                     {"symmetric", is_symmetric(u.arms)},
                     {"lead_side", is_symmetric(u.arms) ? nlohmann::ordered_json() : nlohmann::ordered_json(u.lead_side == 0 ? "left" : "right")},
                     {"feet", std::string(foot_rhythm_name(u.feet))},
                     {"symmetry_switch", u.symmetry_switch},
                     {"rhythm_change", u.rhythm_change},
                     {"lead_foot", u.lead_foot < 0 ? nlohmann::ordered_json() : nlohmann::ordered_json(u.lead_foot == 0 ? "left" : "right")},
                     {"level", u.level ? "crouched" : "standing"},
                     {"facing_deg", 90 * u.facing},
                     {"travel", std::string(travel_name(u.travel))},
                     {"isolation", std::string(isolation_name(u.iso))},
                     {"changes", std::string(change_names(u.changes))}});
  }
  j["units"] = units;
  j["boundary_counts"] = d.boundary_counts;
  j["boundary_times_s"] = d.boundary_times_s;
  j["landing_times_s"] = {{"left", d.landing_times_s[0]}, {"right", d.landing_times_s[1]}};
  return j.dump(2) + "\n";
}

void run_synth(synth_cli& o) {
  if (o.output.empty() || o.output == "-") die_usage("give the BVH file to write with -o OUT.bvh");
  o.options.t_pose = !o.no_t_pose;
  o.options.choreography.family = *move_family_from_name(o.moves);
  const synth_dance d = unwrap(synthesize_dance(o.options));
  std::string truth = o.truth;
  if (truth.empty()) {
    std::filesystem::path p(o.output);
    p.replace_extension(".truth.txt");
    truth = p.string();
  }
  check(write_bvh_file(o.output, d.dance, {0, d.dance.num_frames}));
  check(write_file_atomically(truth, truth_text(d, o.options)));
  if (!o.truth_times.empty()) check(write_file_atomically(o.truth_times, truth_times_text(d)));
  if (!o.beats.empty()) check(write_file_atomically(o.beats, beats_text(d)));
  if (!o.plan.empty()) check(write_file_atomically(o.plan, plan_json(d, o.options)));
  if (!o.quiet) {
    std::cout << "wrote " << o.output << ": " << d.dance.num_frames << " frames at " << o.options.fps << " fps, "
              << d.plan.num_counts << " counts at " << o.options.bpm << " BPM from " << o.options.start_s << " s, "
              << d.plan.units.size() << " units\n";
    std::cout << "wrote " << truth << ": " << d.boundary_counts.size() << " boundary counts (segment with --bpm "
              << o.options.bpm << " --start " << o.options.start_s << ")\n";
  }
}

}  // namespace

void register_synth(CLI::App& app) {
  auto o = std::make_shared<synth_cli>();
  auto* sub = app.add_subcommand("synth", "Write a synthetic dance (BVH, Perfume-like skeleton) and its truth boundaries");
  synth_options& s = o->options;
  sub->add_option("-o,--output", o->output, "BVH file to write")->required();
  sub->add_option("--truth", o->truth, "Truth file to write: one boundary count per line (default: OUT.truth.txt)");
  sub->add_option("--truth-times", o->truth_times, "Also write the boundaries as times (\"12.25s\" lines)");
  sub->add_option("--beats-out", o->beats, "Also write the music's count times (a beat list for --beats)");
  sub->add_option("--plan", o->plan, "Also write the choreography (units, arms, feet, landings) as JSON");
  // The ranges are synthesize_dance's and plan_choreography's (include/dancecut/synth/), except
  // --phrases: at most 100 (800 counts, 6.7 minutes at 120 BPM), so that the slowest tempo at the
  // highest frame rate stays under 400 MB of motion.
  add_number(*sub, "--bpm", s.bpm, {40.0, 240.0, "BPM"}, "Tempo");
  add_number(*sub, "--fps", s.fps, {10.0, 480.0, "fps"}, "Frame rate");
  add_number(*sub, "--start", s.start_s, {0.0, 600.0, "s"}, "Time of count 0 in seconds (at least one beat: the still lead-in)");
  add_whole(*sub, "--phrases", s.choreography.num_phrases, 1, 100, "", "Number of 8-count phrases");
  add_whole(*sub, "--seed", s.choreography.seed, std::uint64_t{0}, ~std::uint64_t{0}, "",
            "Random seed: the same seed gives the same dance");
  sub->add_flag("--no-t-pose", o->no_t_pose, "Do not put a T-pose in frame 0");
  add_number(*sub, "--symmetry-switch", s.choreography.symmetry_switch_probability, {0.0, 1.0, ""},
             "Probability that a boundary inside a phrase switches arm symmetry");
  add_number(*sub, "--rhythm-change", s.choreography.rhythm_change_probability, {0.0, 1.0, ""},
             "Probability that a boundary inside a phrase changes the landing period");
  add_number(*sub, "--jitter", s.jitter_deg, {0.0, 10.0, "deg"}, "Joint jitter: standard deviation on every rotation channel");
  add_number(*sub, "--wobble", s.wobble_beats, {0.0, 0.25, "beats"}, "Tempo wobble: the dancer's timing drifts by up to this");
  add_number(*sub, "--behind", s.behind_beat_s, {-0.2, 0.3, "s"}, "The dancer is this late behind the beat");
  sub->add_option("--moves", o->moves,
                  "Move vocabulary: classic (arms change at every unit start), wide (one kind of change at each "
                  "unit start: figure, symmetry, feet, level, direction, travel, isolation) or wide_b (the same, "
                  "other moves: the held-out family)")
      ->default_val(o->moves)
      ->check(CLI::IsMember({"classic", "wide", "wide_b"}));
  sub->add_flag("-q,--quiet", o->quiet, "Print nothing on success");
  sub->callback([o] { run_synth(*o); });
}

}  // namespace dancecut::cli
