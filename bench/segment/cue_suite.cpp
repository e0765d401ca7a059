// The tuning / held-out tables of docs/evaluation.md ("Wider vocabulary"): the default method (or
// any method) on synthetic suites, count-exact P / R / F1 and the recall of inner unit starts by
// the kind of change. Built and run by bench/segment/cue_suite.sh.
//
//   bench_cue_suite [tune|tunex|tunex2|tunex3|tunex4|heldout|fresh|fresh2|fresh3|all] [--defaults] [--method
//   NAME]
//                   [--misses] [OPTION=VALUE ...]
//   bench_cue_suite takes BPM START LAST_COUNT A.bvh B.bvh ... [--defaults] [OPTION=VALUE ...]
//
// `takes`: the agreement across takes of one choreography (eval/take_agreement.h) on a grid of
// BPM from START s, inner counts 1..LAST_COUNT without the phrase starts, over the whole range and
// over its two halves (choose on one half, report the other), with each take's boundary count.
//
// OPTION is a segment_options field (e.g. score_threshold=1.25) so a sweep can try values on the
// tuning suites without a rebuild; the defaults were chosen that way, on `tune` only.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <string>
#include <vector>

#include "dancecut/bvh/reader.h"
#include "dancecut/eval/synth_suite.h"
#include "dancecut/eval/take_agreement.h"
#include "dancecut/features/feature_set.h"
#include "dancecut/segment/count_grid.h"
#include "suites.h"

using namespace dancecut;

namespace {

struct takes_request {
  double bpm = 0.0, start_s = 0.0;
  std::int64_t last_count = 0;
  std::vector<std::string> files;
};

int run_takes(const takes_request& t, const segment_options& o) {
  std::vector<take_boundaries> cuts;
  for (const std::string& path : t.files) {
    auto m = read_bvh_file(path);
    if (!m) return std::fprintf(stderr, "%s\n", m.error().describe().c_str()), 2;
    auto f = extract_features(*m);
    if (!f) return std::fprintf(stderr, "%s\n", f.error().describe().c_str()), 2;
    auto g = count_grid::from_tempo(t.bpm, t.start_s, m->frame_time_s, m->num_frames);
    if (!g) return std::fprintf(stderr, "%s\n", g.error().describe().c_str()), 2;
    auto s = segment(*f, *g, o);
    if (!s) return std::fprintf(stderr, "%s\n", s.error().describe().c_str()), 2;
    take_boundaries c;
    c.name = path;
    for (const boundary& b : s->boundaries) c.counts.push_back(static_cast<std::int64_t>(b.count));
    cuts.push_back(std::move(c));
  }
  const auto over = [&](std::int64_t first, std::int64_t last) {
    take_agreement_options ao;
    ao.first_count = first;
    ao.last_count = last;
    for (std::int64_t c = 0; c <= last; c += 8) ao.left_out.push_back(c);
    return measure_take_agreement(cuts, ao);
  };
  const std::int64_t mid = t.last_count / 2;
  const auto all = over(1, t.last_count), a = over(1, mid), b = over(mid + 1, t.last_count);
  if (!all || !a || !b) return std::fprintf(stderr, "agreement: bad count range\n"), 2;
  std::printf(
      "counts 1-%lld: mean pairwise F1 exact %.3f, within one count %.3f, kappa %.3f | halves 1-%lld %.3f, "
      "%lld-%lld %.3f | inner boundaries",
      static_cast<long long>(t.last_count), all->mean_f1_exact, all->mean_f1_pm1, all->fleiss_kappa,
      static_cast<long long>(mid), a->mean_f1_exact, static_cast<long long>(mid + 1),
      static_cast<long long>(t.last_count), b->mean_f1_exact);
  for (std::size_t n : all->boundaries) std::printf(" %zu", n);
  // What methods_on_perfume bounds (at 32): every boundary on counts 1-111, phrase starts included.
  std::printf(" | on counts 1-111 (phrase starts too)");
  for (const take_boundaries& c : cuts)
    std::printf(" %lld",
                static_cast<long long>(std::count_if(c.counts.begin(), c.counts.end(),
                                                     [](std::int64_t k) { return k >= 1 && k <= 111; })));
  std::printf("\n");
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  std::string which = "all";
  bool misses = false;
  // The tables start from every cue on (the defaults plus the footwork cue, which they leave
  // off; every_cue_options()). --defaults starts from the library's defaults instead.
  bool defaults = false;
  for (int i = 1; i < argc; ++i) defaults = defaults || std::strcmp(argv[i], "--defaults") == 0;
  segment_options o = defaults ? segment_options{} : every_cue_options();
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
      {"footwork_weight", &o.footwork_weight},
      {"body_persistence", &o.body_persistence},
      {"pose_texture_percentile", &o.pose_texture_percentile},
      {"lead_switch_max_counts", &o.lead_switch_max_counts},
      {"lead_switch_short_counts", &o.lead_switch_short_counts},
      {"lead_switch_interval_tolerance_counts", &o.lead_switch_interval_tolerance_counts},
      {"body_cue_cap", &o.body_cue_cap},
      {"body_texture_factor", &o.body_texture_factor},
      {"lead_switch_weight", &o.lead_switch_weight},
      {"arm_shape_step_leg", &o.arm_shape_step_leg},
      {"foot_pattern_step_leg", &o.foot_pattern_step_leg},
      {"foot_lift_step_leg", &o.foot_lift_step_leg},
      {"arm_motion_step_leg_per_count", &o.arm_motion_step_leg_per_count},
      {"arm_motion_texture_factor", &o.arm_motion_texture_factor},
      {"foot_lift_texture_factor", &o.foot_lift_texture_factor},
      {"foot_lift_texture_percentile", &o.foot_lift_texture_percentile},
      {"arm_shape_weight", &o.arm_shape_weight},
      {"foot_pattern_weight", &o.foot_pattern_weight},
      {"pose_texture_factor", &o.pose_texture_factor},
      {"arm_shape_texture_onset_leg", &o.arm_shape_texture_onset_leg},
      {"foot_phase_offset_counts", &o.foot_phase_offset_counts},
      {"body_texture_held_min", &o.body_texture_held_min},
      {"landing_pattern_weight", &o.landing_pattern_weight},
      {"landing_pattern_step_landings", &o.landing_pattern_step_landings},
      {"landing_pattern_tolerance_counts", &o.landing_pattern_tolerance_counts},
      {"landing_pattern_speed_leg_per_s", &o.landing_pattern_speed_leg_per_s},
      {"landing_pattern_height_leg", &o.landing_pattern_height_leg},
      {"landing_pattern_takeoff_accel_leg_per_s2", &o.landing_pattern_takeoff_accel_leg_per_s2},
      {"landing_pattern_touchdown_height_leg", &o.landing_pattern_touchdown_height_leg},
      {"landing_pattern_texture_factor", &o.landing_pattern_texture_factor},
      {"landing_pattern_texture_percentile", &o.landing_pattern_texture_percentile},
  };
  double cancels = o.lead_switch_cancels_even ? 1.0 : 0.0;
  dbl["lead_switch_cancels_even"] = &cancels;
  double by_sum = o.select_by_sum ? 1.0 : 0.0;
  dbl["select_by_sum"] = &by_sum;
  std::map<std::string, int*> ints = {{"novelty_window_counts", &o.novelty_window_counts},
                                      {"min_gap_counts", &o.min_gap_counts},
                                      {"body_window_counts", &o.body_window_counts},
                                      {"pose_window_counts", &o.pose_window_counts},
                                      {"pose_samples_per_count", &o.pose_samples_per_count}};
  takes_request takes;
  bool takes_mode = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--defaults") continue;  // read above
    if (a == "takes" && i + 3 < argc) {
      takes_mode = true;
      takes.bpm = std::atof(argv[++i]);
      takes.start_s = std::atof(argv[++i]);
      takes.last_count = std::atoll(argv[++i]);
    } else if (takes_mode && a.find('=') == std::string::npos)
      takes.files.push_back(a);
    else if (a == "tune" || a == "tunex" || a == "heldout" || a == "fresh" || a == "fresh2" ||
             a == "fresh3" || a == "tunex2" || a == "tunex3" || a == "tunex4" || a == "all")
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
                 "usage: bench_cue_suite [tune|tunex|tunex2|tunex3|tunex4|heldout|fresh|fresh2|fresh3|all] "
                 "[--defaults] "
                 "[--method M] "
                 "[--misses] [OPTION=VALUE ...]\n"
                 "       bench_cue_suite takes BPM START LAST_COUNT A.bvh B.bvh ... [--defaults] "
                 "[OPTION=VALUE ...]\n"),
             2;
    }
  }
  o.lead_switch_cancels_even = cancels != 0.0;
  o.select_by_sum = by_sum != 0.0;
  if (takes_mode) {
    if (takes.files.size() < 2) return std::fprintf(stderr, "takes: give at least 2 BVH files\n"), 2;
    return run_takes(takes, o);
  }
  for (const synth_suite& s : bench::suites(which)) {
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
