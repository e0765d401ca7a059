// The tuning / held-out tables of docs/evaluation.md ("Wider vocabulary"): the default method (or
// any method) on synthetic suites, count-exact P / R / F1 and the recall of inner unit starts by
// the kind of change. Built and run by bench/segment/cue_suite.sh.
//
//   bench_cue_suite [tune|heldout|all] [--method NAME] [--misses] [OPTION=VALUE ...]
//
// OPTION is a segment_options field (e.g. score_threshold=1.25) so a sweep can try values on the
// tuning suites without a rebuild; the defaults were chosen that way, on `tune` only.
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <string>
#include <vector>

#include "dancecut/eval/synth_suite.h"

using namespace dancecut;

namespace {

std::vector<std::uint64_t> range(std::uint64_t a, int n) {
  std::vector<std::uint64_t> v;
  for (int i = 0; i < n; ++i) v.push_back(a + static_cast<std::uint64_t>(i));
  return v;
}

std::vector<synth_suite> suites(const std::string& which) {
  std::vector<synth_suite> s;
  const auto add = [&](std::string name, move_family f, std::uint64_t first, int n, double j, double w,
                       double b) {
    synth_suite x;
    x.name = std::move(name);
    x.family = f;
    x.seeds = range(first, n);
    x.jitter_deg = j, x.wobble_beats = w, x.behind_beat_s = b;
    s.push_back(x);
  };
  if (which == "tune" || which == "all") {
    add("tune wide clean (seeds 1001-1024)", move_family::wide, 1001, 24, 0, 0, 0);
    add("tune wide noisy (seeds 1101-1124)", move_family::wide, 1101, 24, 1.0, 0.05, 0.0);
    add("tune classic noisy (seeds 1201-1212)", move_family::classic, 1201, 12, 1.0, 0.05, 0.03);
  }
  if (which == "heldout" || which == "all") {
    add("held-out wide noisy (seeds 1-24)", move_family::wide, 1, 24, 1.0, 0.05, 0.0);
    add("held-out wide_b noisy (seeds 1-24)", move_family::wide_b, 1, 24, 1.0, 0.05, 0.0);
    add("held-out wide heavy (seeds 101-124)", move_family::wide, 101, 24, 1.5, 0.1, 0.04);
    add("held-out wide_b heavy (seeds 101-124)", move_family::wide_b, 101, 24, 1.5, 0.1, 0.04);
    add("held-out classic noisy (seeds 101-106)", move_family::classic, 101, 6, 1.0, 0.05, 0.03);
  }
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  std::string which = "all";
  bool misses = false;
  segment_options o;
  o.body_cue_weight = 1.5;  // the tables are of the body cues on (off by default, segmentation.md 4)
  o.lead_switch_weight = 1.0;
  std::map<std::string, double*> dbl = {
      {"beta_beats", &o.beta_beats},
      {"novelty_weight", &o.novelty_weight},
      {"foot_novelty_weight", &o.foot_novelty_weight},
      {"symmetry_weight", &o.symmetry_weight},
      {"rhythm_weight", &o.rhythm_weight},
      {"effort_weight", &o.effort_weight},
      {"even_penalty", &o.even_penalty},
      {"odd_count_penalty", &o.odd_count_penalty},
      {"score_threshold", &o.score_threshold},
      {"level_step_leg", &o.level_step_leg},
      {"turn_step_deg", &o.turn_step_deg},
      {"travel_step_body_per_count", &o.travel_step_body_per_count},
      {"sway_step_leg", &o.sway_step_leg},
      {"twist_step_deg", &o.twist_step_deg},
      {"tilt_step_deg", &o.tilt_step_deg},
      {"kick_step_leg", &o.kick_step_leg},
      {"foot_rhythm_step_leg_per_s", &o.foot_rhythm_step_leg_per_s},
      {"body_cue_weight", &o.body_cue_weight},
      {"body_dead_zone", &o.body_dead_zone},
      {"body_cue_cap", &o.body_cue_cap},
      {"lead_switch_weight", &o.lead_switch_weight},
  };
  std::map<std::string, int*> ints = {{"novelty_window_counts", &o.novelty_window_counts},
                                      {"min_gap_counts", &o.min_gap_counts},
                                      {"body_window_counts", &o.body_window_counts}};
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "tune" || a == "heldout" || a == "all")
      which = a;
    else if (a == "--misses")
      misses = true;
    else if (a == "--method" && i + 1 < argc) {
      const auto m = method_from_name(argv[++i]);
      if (!m) return std::fprintf(stderr, "unknown method %s\n", argv[i]), 2;
      o.which = *m;
    } else if (const auto eq = a.find('='); eq != std::string::npos) {
      const std::string k = a.substr(0, eq);
      const double v = std::atof(a.c_str() + eq + 1);
      if (dbl.count(k))
        *dbl[k] = v;
      else if (ints.count(k))
        *ints[k] = static_cast<int>(v);
      else
        return std::fprintf(stderr, "unknown option %s\n", k.c_str()), 2;
    } else {
      return std::fprintf(
                 stderr,
                 "usage: bench_cue_suite [tune|heldout|all] [--method M] [--misses] [OPTION=VALUE ...]\n"),
             2;
    }
  }
  for (const synth_suite& s : suites(which)) {
    const auto r = score_synth_suite(s, o);
    if (!r) return std::fprintf(stderr, "%s: %s\n", s.name.c_str(), r.error().describe().c_str()), 1;
    std::printf("%-42s P %.3f R %.3f F1 %.3f (pm1 F1 %.3f) |", s.name.c_str(), r->exact.precision,
                r->exact.recall, r->exact.f1, r->pm1.f1);
    for (const kind_recall& k : r->by_kind) std::printf(" %s %zu/%zu", k.kind.c_str(), k.hits, k.truth);
    std::printf("\n");
    if (misses) {
      for (const std::string& m : r->misses) std::printf("    miss %s\n", m.c_str());
      for (const std::string& m : r->extras) std::printf("    extra %s\n", m.c_str());
    }
  }
  return 0;
}
