// Where the tempo's motion cues fall against a given count grid: for a BVH and a grid (BPM, count
// 0), each novelty channel folded on the beat (its profile's peak and its circular mean phase, in
// beats from the nearest count), the toe landings the down phase reads, the kinematic beats the
// Beat Align Score and compose's motion beats read (quality/dance_quality.h), and the estimate
// of `dancecut tempo` (its count 0 and the down-phase check's note). Built by cue_phase.sh.
//   cue_phase FILE BPM COUNT0_S [FROM_S [TO_S] | @WINDOWS]
// Only what lies within [FROM_S, TO_S] (default: from a quarter beat before count 0 to the end),
// or within any of the windows of the file WINDOWS ("FROM_S TO_S" per line), is folded; with
// windows the estimate is left out (the per-unit comparison of docs/tempo.md reads the units of a
// composed dance in its source takes).
#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "dancecut/io/motion_file.h"
#include "dancecut/quality/dance_quality.h"
#include "dancecut/skeleton/forward_kinematics.h"
#include "dancecut/tempo/motion_novelty.h"
#include "dancecut/tempo/rhythm.h"

using namespace dancecut;

namespace {

constexpr int k_bins = 32;

double wrap(double x) { return x - std::round(x); }

// Peak (beats from the count, -0.5..0.5) and circular mean phase of a folded profile.
void report(const char* name, const std::vector<double>& prof, double count) {
  if (std::getenv("CUE_RAW")) {  // the profile itself, for summing over files
    std::printf("raw %s", name);
    for (double v : prof) std::printf(" %.6g", v);
    std::printf("\n");
  }
  std::vector<double> s(k_bins, 0.0);  // circular smoothing, sigma one bin
  for (int i = 0; i < k_bins; ++i)
    for (int d = -3; d <= 3; ++d) s[i] += prof[(i + d + k_bins) % k_bins] * std::exp(-0.5 * d * d);
  const int best = static_cast<int>(std::max_element(s.begin(), s.end()) - s.begin());
  std::complex<double> z = 0.0;
  double mean = 0.0;
  for (int i = 0; i < k_bins; ++i) mean += prof[i] / k_bins;
  for (int i = 0; i < k_bins; ++i) z += (prof[i] - mean) * std::polar(1.0, 2.0 * M_PI * (i + 0.5) / k_bins);
  std::printf("%-22s peak %+.3f beat, circular mean %+.3f beat (resultant %.2f), n %.0f\n", name,
              wrap((best + 0.5) / k_bins), wrap(std::arg(z) / (2.0 * M_PI)),
              std::abs(z) / std::max(1e-12, mean * k_bins), count);
}

int bin_of(double t, double c0, double beat) {
  const double x = (t - c0) / beat;
  return std::min(k_bins - 1, static_cast<int>((x - std::floor(x)) * k_bins));
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 4) {
    std::fprintf(stderr, "usage: cue_phase FILE BPM COUNT0_S [FROM_S [TO_S]]\n");
    return 2;
  }
  result<motion> m = read_motion(argv[1]);
  if (!m) {
    std::fprintf(stderr, "%s: %s\n", argv[1], m.error().describe().c_str());
    return 1;
  }
  const double bpm = std::atof(argv[2]), c0 = std::atof(argv[3]), beat = 60.0 / bpm;
  std::vector<std::pair<double, double>> windows;
  const bool from_file = argc > 4 && argv[4][0] == '@';
  if (from_file) {
    if (FILE* f = std::fopen(argv[4] + 1, "r")) {
      double a = 0, b = 0;
      while (std::fscanf(f, "%lf %lf", &a, &b) == 2) windows.emplace_back(a, b);
      std::fclose(f);
    }
  } else {
    windows.emplace_back(argc > 4 ? std::atof(argv[4]) : c0 - 0.25 * beat,
                         argc > 5 ? std::atof(argv[5]) : m->duration_s());
  }
  const auto outside = [&](double t) {
    for (const auto& [a, b] : windows)
      if (t >= a && t <= b) return false;
    return true;
  };
  result<motion_signals> s = compute_motion_signals(*m);
  if (!s) {
    std::fprintf(stderr, "%s: %s\n", argv[1], s.error().describe().c_str());
    return 1;
  }
  for (const novelty_envelope& e : s->channels) {
    std::vector<double> prof(k_bins, 0.0), cnt(k_bins, 0.0);
    for (std::size_t i = 0; i < e.values.size(); ++i) {
      const double t = e.time_of(i);
      if (outside(t)) continue;
      prof[bin_of(t, c0, beat)] += e.values[i];
      cnt[bin_of(t, c0, beat)] += 1.0;
    }
    for (int b = 0; b < k_bins; ++b) prof[b] = cnt[b] > 0 ? prof[b] / cnt[b] : 0.0;
    report(e.name.c_str(), prof, 0);
  }
  const auto events = [&](const char* name, const std::vector<double>& times) {
    std::vector<double> h(k_bins, 0.0);
    double n = 0, sum = 0;
    for (double t : times) {
      if (outside(t)) continue;
      h[bin_of(t, c0, beat)] += 1.0;
      sum += wrap((t - c0) / beat);
      ++n;
    }
    report(name, h, n);
    std::printf("%-22s mean signed phase %+.3f beat\n", "", n > 0 ? sum / n : 0.0);
  };
  if (std::getenv("CUE_LANDINGS")) {  // the landing times themselves, one line
    std::printf("landings");
    for (double t : s->landing_times_s) std::printf(" %.4f", t);
    std::printf("\n");
  }
  events("toe landings", s->landing_times_s);
  result<poses> p = forward_kinematics(*m);
  if (p) {
    const std::vector<std::size_t> pts = scored_joints(m->skeleton);
    events("kinematic beats", kinematic_beats(*p, pts, m->fps(), quality_options{}.kinetic_smoothing_s));
  }
  result<rhythm_estimate> e =
      from_file ? result<rhythm_estimate>(make_error(error_code::usage, "windows")) : estimate_rhythm(*m);
  if (e) {
    std::printf(
        "estimate: %.2f BPM, count 0 %.4f s (%+.3f beat from the grid's), dance start %.3f s (%+.3f beat)\n",
        e->bpm, e->count0_s, (e->count0_s - c0) / beat, e->dance_start_s, (e->dance_start_s - c0) / beat);
    for (const std::string& n : e->notes)
      if (n.find("down") != std::string::npos || n.find("moved") != std::string::npos)
        std::printf("  %s\n", n.c_str());
  }
  return 0;
}
