// Why a new arm figure of the same symmetry is found or missed (docs/evaluation.md "A new figure
// on the held-out family"): for every inner unit start of a suite whose change is `figure`, the
// figures before and after, whether the default method marks it, and what the arm cues read at
// that count and at its neighbours (the arm shape and the wrist path, leg lengths and their
// ratios to the steps used, the count's score, the boundaries kept next to it). Built and run by
// bench/segment/figure_why.sh.
//
//   bench_figure_why SUITE [--all] [--kind K] [OPTION=VALUE ...]
//
// SUITE is a suite name of suites.h (tune, tunex, tunex2, heldout, fresh, fresh2, fresh3, ...);
// only its wide / wide_b suites are read. --all prints the hits too (default: misses only);
// --kind picks another kind of change (figure by default). OPTION: a double segment_options
// field from the short list below.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <string>
#include <vector>

#include "dancecut/eval/synth_suite.h"
#include "dancecut/features/feature_set.h"
#include "dancecut/features/signal.h"
#include "dancecut/segment/count_grid.h"
#include "dancecut/synth/choreography.h"
#include "suites.h"

using namespace dancecut;

namespace {

std::string changes_of(std::uint32_t bits) { return change_names(bits); }

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2)
    return std::fprintf(stderr, "usage: bench_figure_why SUITE [--all] [--kind K] [OPTION=VALUE ...]\n"), 2;
  const std::string which = argv[1];
  bool all = false;
  long only_seed = -1;
  bool texture = false;  // --texture: per dance, the arms' texture percentile (leg lengths)  // --dance SEED:
                         // every count of that dance
  std::string kind = "figure";
  segment_options o;
  std::map<std::string, double*> dbl = {
      {"arm_shape_step_leg", &o.arm_shape_step_leg},
      {"arm_motion_step_leg_per_count", &o.arm_motion_step_leg_per_count},
      {"arm_shape_weight", &o.arm_shape_weight},
      {"pose_texture_factor", &o.pose_texture_factor},
      {"arm_shape_texture_onset_leg", &o.arm_shape_texture_onset_leg},
      {"arm_motion_texture_factor", &o.arm_motion_texture_factor},
      {"score_threshold", &o.score_threshold},
      {"odd_count_penalty", &o.odd_count_penalty},
      {"even_penalty", &o.even_penalty},
  };
  for (int i = 2; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--all")
      all = true;
    else if (a == "--texture")
      texture = true;
    else if (a == "--dance" && i + 1 < argc)
      only_seed = std::atol(argv[++i]);
    else if (a == "--kind" && i + 1 < argc)
      kind = argv[++i];
    else if (const auto eq = a.find('='); eq != std::string::npos && dbl.count(a.substr(0, eq)))
      *dbl[a.substr(0, eq)] = std::atof(a.c_str() + eq + 1);
    else
      return std::fprintf(stderr, "unknown argument %s\n", a.c_str()), 2;
  }
  std::printf(
      "# seed count from->to hit | score k-1 k k+1 | arm_shape leg (ratio) | arm_motion leg/count (ratio) | "
      "steps used shape/motion | kept k-2..k+2\n");
  for (const synth_suite& s : bench::suites(which)) {
    if (s.family == move_family::classic && !texture) continue;
    std::printf("## %s\n", s.name.c_str());
    for (std::uint64_t seed : s.seeds) {
      if (only_seed >= 0 && seed != static_cast<std::uint64_t>(only_seed)) continue;
      const synth_options so = suite_dance_options(s, seed);
      auto d = synthesize_dance(so);
      if (!d) return std::fprintf(stderr, "%s\n", d.error().describe().c_str()), 1;
      auto f = extract_features(d->dance);
      if (!f) return std::fprintf(stderr, "%s\n", f.error().describe().c_str()), 1;
      auto g = count_grid::from_tempo(so.bpm, so.start_s, d->dance.frame_time_s, d->dance.num_frames);
      if (!g) return std::fprintf(stderr, "%s\n", g.error().describe().c_str()), 1;
      auto r = segment(*f, *g, o);
      if (!r) return std::fprintf(stderr, "%s\n", r.error().describe().c_str()), 1;
      std::vector<char> kept(g->size() + 2, 0);
      for (const boundary& b : r->boundaries) kept[b.count] = 1;
      const body_cue_values& c = r->body;
      const auto at = [](const std::vector<double>& v, long k) {
        return k >= 0 && k < static_cast<long>(v.size()) ? v[static_cast<std::size_t>(k)] : NAN;
      };
      if (texture) {
        const std::span<const double> inner(c.arm_shape_leg.begin() + 1, c.arm_shape_leg.end() - 1);
        std::printf("texture %llu p%.0f %.3f\n", static_cast<unsigned long long>(seed),
                    o.pose_texture_percentile, percentile(inner, o.pose_texture_percentile));
        continue;
      }
      if (only_seed >= 0) {
        std::vector<int> start(g->size() + 1, -1);
        for (std::size_t i = 0; i < d->plan.units.size(); ++i)
          start[static_cast<std::size_t>(d->plan.units[i].first_count)] = static_cast<int>(i);
        for (std::size_t k = 0; k < g->size(); ++k) {
          const int u = start[k];
          std::printf(
              "%3zu %-6s %-22s %c score %6.2f shape %.2f (%.2f) motion %.2f (%.2f)\n", k,
              u >= 0 ? change_names(d->plan.units[static_cast<std::size_t>(u)].changes).c_str() : "",
              u >= 0 ? std::string(arm_pattern_name(d->plan.units[static_cast<std::size_t>(u)].arms)).c_str()
                     : "",
              kept[k] ? 'X' : '.', r->count_scores[k], c.arm_shape_leg[k], c.arm_shape_change[k],
              c.arm_motion_leg[k], c.arm_motion_change[k]);
        }
        continue;
      }
      for (std::size_t i = 1; i < d->plan.units.size(); ++i) {
        const synth_unit& u = d->plan.units[i];
        const synth_unit& p = d->plan.units[i - 1];
        const long k = u.first_count;
        if (k % 8 == 0) continue;
        if (changes_of(u.changes) != kind) continue;
        const bool hit = kept[static_cast<std::size_t>(k)] != 0;
        if (hit && !all) continue;
        std::printf("%4llu %3ld %s->%s %s | %5.2f %5.2f %5.2f | %.2f (%.2f) | %.2f (%.2f) | %.2f/%.2f | ",
                    static_cast<unsigned long long>(seed), k, std::string(arm_pattern_name(p.arms)).c_str(),
                    std::string(arm_pattern_name(u.arms)).c_str(), hit ? "HIT " : "MISS",
                    at(r->count_scores, k - 1), at(r->count_scores, k), at(r->count_scores, k + 1),
                    at(c.arm_shape_leg, k), at(c.arm_shape_change, k), at(c.arm_motion_leg, k),
                    at(c.arm_motion_change, k), c.arm_shape_step_used_leg, c.arm_motion_step_used_leg);
        for (long j = k - 2; j <= k + 2; ++j)
          std::printf("%c", j >= 0 && kept[static_cast<std::size_t>(j)] ? 'X' : '.');
        // A-B-A: the unit before is 2 counts and the one before it had these arms (the trajectory
        // change's repeat rule compares the counts after with the 2 counts before those).
        const bool aba = i >= 2 && p.num_counts == 2 && d->plan.units[i - 2].arms == u.arms &&
                         d->plan.units[i - 2].lead_side == u.lead_side;
        std::printf(" units %d+%d%s\n", p.num_counts, u.num_counts, aba ? " ABA" : "");
      }
    }
  }
  return 0;
}
