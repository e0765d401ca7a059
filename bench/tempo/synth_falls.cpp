// How fast the synthetic dancer's centre of mass falls, and how fast its feet move, at its true
// frame rate and at twice it: the two measures of check_frame_rate (motion_check.h,
// docs/conventions.md "Frame rate") over families x tempos x seeds.
//   synth_falls [--bpm 100:170:10] [--fps 40] [--seeds N] [--seed-base B] [--jitter DEG] [--wobble BEATS]
//               [--behind S] [--phrases N] [--families wide,wide_b,classic] [--rows] [--where G]
// --rows prints one line per dance; --where G prints, per dance, the counts whose one-count slice
// falls faster than G g (where the fall comes from). Built by synth_falls.sh.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <string>
#include <vector>

#include "dancecut/skeleton/motion_check.h"
#include "dancecut/synth/dancer.h"
#include "list_option.h"

using namespace dancecut;

namespace {

std::vector<std::string> parse_names(const std::string& s) {
  std::vector<std::string> out;
  std::size_t p = 0;
  while (p <= s.size()) {
    const std::size_t q = s.find(',', p);
    out.push_back(s.substr(p, q == std::string::npos ? std::string::npos : q - p));
    if (q == std::string::npos) break;
    p = q + 1;
  }
  return out;
}

frame_rate_check check(const motion& m) {
  const body_roles roles = find_body_roles(m);
  return check_frame_rate(m, roles, measure_body(m, roles));
}

// Frames [first, first + n) of m as a motion of their own. Copies only those frames (copying m
// whole, then cutting, made --where quadratic in the dance's length).
motion slice(const motion& m, std::size_t first, std::size_t n) {
  motion s;
  s.skeleton = m.skeleton;
  s.frame_time_s = m.frame_time_s;
  s.source = m.source;
  const std::size_t ch = m.skeleton.num_channels();
  s.values.assign(m.values.begin() + static_cast<std::ptrdiff_t>(first * ch),
                  m.values.begin() + static_cast<std::ptrdiff_t>((first + n) * ch));
  s.num_frames = n;
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<double> bpms = parse_list("100:170:10"), fpss = parse_list("40");
  std::vector<std::string> families = parse_names("wide,wide_b,classic");
  int seeds = 3, seed_base = 1, phrases = 4;
  double jitter = 0.0, wobble = 0.0, behind = 0.0, where = 0.0;
  bool rows = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() { return i + 1 < argc ? std::string(argv[++i]) : std::string(); };
    if (a == "--bpm")
      bpms = parse_list(next());
    else if (a == "--fps")
      fpss = parse_list(next());
    else if (a == "--seeds")
      seeds = std::atoi(next().c_str());
    else if (a == "--seed-base")
      seed_base = std::atoi(next().c_str());
    else if (a == "--jitter")
      jitter = std::atof(next().c_str());
    else if (a == "--wobble")
      wobble = std::atof(next().c_str());
    else if (a == "--behind")
      behind = std::atof(next().c_str());
    else if (a == "--phrases")
      phrases = std::atoi(next().c_str());
    else if (a == "--families")
      families = parse_names(next());
    else if (a == "--rows")
      rows = true;
    else if (a == "--where")
      where = std::atof(next().c_str());
    else {
      std::fprintf(stderr, "synth_falls: unknown option %s\n", a.c_str());
      return 2;
    }
  }
  std::printf(
      "| family | dances | fall at 1x (g) | feet at 1x (BH/s) | fall at 2x | feet at 2x | flagged at 1x | at "
      "2x |\n");
  std::printf("|---|---|---|---|---|---|---|---|\n");
  for (const std::string& fam : families) {
    const std::optional<move_family> family = move_family_from_name(fam);
    if (!family) {
      std::fprintf(stderr, "synth_falls: unknown family '%s'; expected classic, wide or wide_b\n",
                   fam.c_str());
      return 2;
    }
    double f1lo = 1e9, f1hi = 0, v1lo = 1e9, v1hi = 0, f2lo = 1e9, f2hi = 0, v2lo = 1e9, v2hi = 0;
    int n = 0, flag1 = 0, flag2 = 0;
    for (double bpm : bpms) {
      for (double fps : fpss) {
        for (int k = 0; k < seeds; ++k) {
          synth_options so;
          so.bpm = bpm;
          so.fps = fps;
          so.jitter_deg = jitter;
          so.wobble_beats = wobble;
          so.behind_beat_s = behind;
          so.choreography.family = *family;
          so.choreography.num_phrases = phrases;
          so.choreography.seed = static_cast<std::uint64_t>(seed_base + k);
          result<synth_dance> d = synthesize_dance(so);
          if (!d) {
            std::fprintf(stderr, "synth_falls: %s\n", d.error().message.c_str());
            return 1;
          }
          const frame_rate_check c = check(d->dance);
          motion wrong = d->dance;
          if (status s = override_frame_rate(wrong, 2.0 * fps); !s) {
            std::fprintf(stderr, "synth_falls: %s\n", s.error().message.c_str());
            return 1;
          }
          const frame_rate_check w = check(wrong);
          ++n;
          flag1 += c.suspicious;
          flag2 += w.suspicious;
          f1lo = std::min(f1lo, c.centre_fall_p99_g), f1hi = std::max(f1hi, c.centre_fall_p99_g);
          v1lo = std::min(v1lo, c.foot_p95_bh_per_s), v1hi = std::max(v1hi, c.foot_p95_bh_per_s);
          f2lo = std::min(f2lo, w.centre_fall_p99_g), f2hi = std::max(f2hi, w.centre_fall_p99_g);
          v2lo = std::min(v2lo, w.foot_p95_bh_per_s), v2hi = std::max(v2hi, w.foot_p95_bh_per_s);
          if (rows)
            std::printf("  %s %g BPM %g fps seed %d: fall %.2f g feet %.2f%s | 2x: fall %.2f feet %.2f%s\n",
                        fam.c_str(), bpm, fps, seed_base + k, c.centre_fall_p99_g, c.foot_p95_bh_per_s,
                        c.suspicious ? " FLAGGED" : "", w.centre_fall_p99_g, w.foot_p95_bh_per_s,
                        w.suspicious ? " flagged" : "");
          if (where > 0.0) {
            const motion& m = d->dance;
            const double beat = 60.0 / bpm;
            std::string hot;
            for (int count = -1; count <= d->plan.num_counts; ++count) {
              const double t0 = so.start_s + (count - 0.5) * beat;
              const auto f0 = static_cast<std::size_t>(std::max(0.0, std::floor(t0 / m.frame_time_s)));
              const auto nf = static_cast<std::size_t>(std::ceil(beat / m.frame_time_s)) + 1;
              if (f0 + nf > m.num_frames) break;
              const frame_rate_check s = check(slice(m, f0, nf));
              if (s.centre_fall_p99_g > where) {
                char buf[64];
                std::snprintf(buf, sizeof buf, " %d(%.2f)", count, s.centre_fall_p99_g);
                hot += buf;
              }
            }
            std::printf("  %s %g BPM seed %d: counts falling > %.2f g:%s\n", fam.c_str(), bpm, seed_base + k,
                        where, hot.empty() ? " none" : hot.c_str());
          }
        }
      }
    }
    std::printf("| %s | %d | %.2f-%.2f | %.2f-%.2f | %.2f-%.2f | %.2f-%.2f | %d | %d |\n", fam.c_str(), n,
                f1lo, f1hi, v1lo, v1hi, f2lo, f2hi, v2lo, v2hi, flag1, flag2);
  }
  return 0;
}
