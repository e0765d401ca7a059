// The landing detector (features/foot_contact.h) against the synthetic dancer's planned landings
// (synth_dance::landing_times_s, the dancer's own clock: wobble and lateness included): per foot,
// the detected landings are matched one-to-one to the planned ones within a window (beats), and
// the spurious (detected, unmatched) and missed (planned, unmatched) landings and the matched
// ones' timing error (detected - planned, beats) are pooled over a suite's dances. Built and run by
// bench/segment/landing_check.sh (docs/features.md, "Foot contact").
//
//   bench_landing_check MODE [--steady] [window=BEATS] [OPTION=VALUE ...]
//
// Without --steady the detector runs with the features' thresholds (feature_options::contact);
// --steady starts from the landing pattern's own (segment_options::landing_pattern_*). OPTION is a
// contact_thresholds field, so a sweep needs no rebuild.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>
#include <vector>

#include "dancecut/eval/boundary_match.h"
#include "dancecut/eval/synth_suite.h"
#include "dancecut/features/feature_set.h"
#include "dancecut/features/foot_contact.h"
#include "dancecut/segment/segmentation.h"
#include "suites.h"

using namespace dancecut;

namespace {

double pct(std::vector<double> v, double p) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(std::lround(p / 100.0 * static_cast<double>(v.size() - 1)))];
}

}  // namespace

int main(int argc, char** argv) {
  std::string which = "tune";
  double window_beats = 0.35;
  const feature_options fo;
  contact_thresholds th = fo.contact;
  std::map<std::string, double*> dbl = {
      {"landing_speed_leg_per_s", &th.landing_speed_leg_per_s},
      {"takeoff_accel_leg_per_s2", &th.takeoff_accel_leg_per_s2},
      {"lift_height_leg", &th.lift_height_leg},
      {"landing_max_height_leg", &th.landing_max_height_leg},
      {"touchdown_height_leg", &th.touchdown_height_leg},
      {"window", &window_beats},
  };
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "tune" || a == "tunex" || a == "tunex2" || a == "heldout" || a == "fresh" || a == "fresh2" ||
        a == "fresh3" || a == "all") {
      which = a;
    } else if (a == "--steady") {
      const segment_options so;
      th.landing_speed_leg_per_s = so.landing_pattern_speed_leg_per_s;
      th.landing_max_height_leg = so.landing_pattern_height_leg;
      th.takeoff_accel_leg_per_s2 = so.landing_pattern_takeoff_accel_leg_per_s2;
      th.touchdown_height_leg = so.landing_pattern_touchdown_height_leg;
    } else if (const auto eq = a.find('='); eq != std::string::npos && dbl.count(a.substr(0, eq))) {
      *dbl[a.substr(0, eq)] = std::atof(a.c_str() + eq + 1);
    } else {
      return std::fprintf(stderr,
                          "usage: bench_landing_check MODE [--steady] [window=BEATS] "
                          "[OPTION=VALUE ...]\n"),
             2;
    }
  }
  for (const synth_suite& s : bench::suites(which)) {
    std::size_t planned = 0, detected = 0, matched = 0;
    std::vector<double> err;
    for (std::uint64_t seed : s.seeds) {
      const synth_options so = suite_dance_options(s, seed);
      result<synth_dance> d = synthesize_dance(so);
      if (!d) return std::fprintf(stderr, "%s\n", d.error().describe().c_str()), 1;
      result<feature_set> f = extract_features(d->dance, fo);
      if (!f) return std::fprintf(stderr, "%s\n", f.error().describe().c_str()), 1;
      const double beat = 60.0 / so.bpm, dt = d->dance.frame_time_s;
      for (int side = 0; side < 2; ++side) {
        // The detector again on the features' own toe signals, with the thresholds given.
        const foot_signals& ft = side == 0 ? f->left_foot : f->right_foot;
        const std::size_t b = f->first_frame, na = ft.speed_leg_per_s.size() - b;
        std::vector<std::uint8_t> contact(na);
        const contact_events ev = detect_contacts(std::span(ft.speed_leg_per_s).subspan(b),
                                                  std::span(ft.accel_leg_per_s2).subspan(b),
                                                  std::span(ft.height_leg).subspan(b), th, contact);
        // Only the dance (half a beat either side of its counts): the still lead-in has no planned landing.
        const double from = d->count_times_s.front() - 0.5 * beat, to = d->count_times_s.back() + 0.5 * beat;
        const auto inside = [&](double x) { return x >= from && x <= to; };
        std::vector<double> est, ref;
        for (std::size_t l : ev.landings)
          if (inside(static_cast<double>(l + b) * dt)) est.push_back(static_cast<double>(l + b) * dt);
        for (double x : d->landing_times_s[side])
          if (inside(x)) ref.push_back(x);
        const auto pairs = match_boundaries(ref, est, window_beats * beat);
        planned += ref.size(), detected += est.size(), matched += pairs.size();
        for (const auto& [r, e] : pairs) err.push_back((est[e] - ref[r]) / beat);
      }
    }
    std::printf(
        "%-32s planned %zu detected %zu | spurious %zu (%.1f %%) missed %zu (%.1f %%) | late (beats) p5 %.3f "
        "p50 %.3f p95 %.3f\n",
        s.name.c_str(), planned, detected, detected - matched,
        100.0 * static_cast<double>(detected - matched) / static_cast<double>(planned), planned - matched,
        100.0 * static_cast<double>(planned - matched) / static_cast<double>(planned), pct(err, 5),
        pct(err, 50), pct(err, 95));
  }
  return 0;
}
