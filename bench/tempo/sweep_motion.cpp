// Motion tempo sweep: synthetic dances (dancecut synth, known tempo and count 0) over tempo x
// frame rate x seed, through the same BVH text the CLI reads, scored like bench/tempo/run.sh:
// tempo within 2 % (octave right) and count 0 within 1/4 beat of the truth.
//   sweep_motion [--bpm 70:180:10] [--fps 30,40,60,120] [--seeds N] [--seed-base B] [--jitter DEG]
//                [--wobble BEATS] [--behind S] [--start S] [--phrases N] [--bench-seeds] [--quiet] [--notes]
//                [--rhythm-change P] [--symmetry-switch P] [--grep TEXT]
// --bench-seeds uses run.sh's one seed per cell, (bpm + fps) % 7 + 1; otherwise seeds are
// B + (bpm + fps + i * 11) % 97 for i < N, so cells do not share a seed. Built by sweep_motion.sh.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "dancecut/bvh/reader.h"
#include "dancecut/bvh/writer.h"
#include "dancecut/synth/dancer.h"
#include "dancecut/tempo/rhythm.h"
#include "list_option.h"

using namespace dancecut;

int main(int argc, char** argv) {
  std::vector<double> bpms = parse_list("70:180:10"), fpss = parse_list("30,40,60,120");
  int seeds = 1, seed_base = 1, phrases = 4;
  double jitter = 1.0, wobble = 0.05, behind = 0.0, start = 2.0, rhythm_change = 1.0, symmetry_switch = 0.7;
  bool bench_seeds = false, quiet = false, notes = false;
  std::string grep;  // --grep STR: print the notes containing STR for every dance
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() { return i + 1 < argc ? std::string(argv[++i]) : std::string(); };
    if (a == "--bpm") bpms = parse_list(next());
    else if (a == "--fps") fpss = parse_list(next());
    else if (a == "--seeds") seeds = std::atoi(next().c_str());
    else if (a == "--seed-base") seed_base = std::atoi(next().c_str());
    else if (a == "--jitter") jitter = std::atof(next().c_str());
    else if (a == "--wobble") wobble = std::atof(next().c_str());
    else if (a == "--behind") behind = std::atof(next().c_str());
    else if (a == "--start") start = std::atof(next().c_str());
    else if (a == "--rhythm-change") rhythm_change = std::atof(next().c_str());
    else if (a == "--symmetry-switch") symmetry_switch = std::atof(next().c_str());
    else if (a == "--phrases") phrases = std::atoi(next().c_str());
    else if (a == "--bench-seeds") bench_seeds = true;
    else if (a == "--quiet") quiet = true;
    else if (a == "--notes") notes = true;
    else if (a == "--grep") grep = next();
    else {
      std::fprintf(stderr, "sweep_motion: unknown option %s\n", a.c_str());
      return 2;
    }
  }
  int total = 0, octave_ok = 0, c0_ok = 0, half_beat = 0;
  double time_s = 0.0;
  if (!quiet) {
    std::printf("| true BPM | fps | seed | estimated BPM | error %% | octave ok | count 0 error (beats) | dance start s |\n");
    std::printf("|---|---|---|---|---|---|---|---|\n");
  }
  for (double fps : fpss) {
    for (double bpm : bpms) {
      for (int i = 0; i < (bench_seeds ? 1 : seeds); ++i) {
        const int b = static_cast<int>(std::lround(bpm)), f = static_cast<int>(std::lround(fps));
        const std::uint64_t seed = bench_seeds ? static_cast<std::uint64_t>((b + f) % 7 + 1)
                                               : static_cast<std::uint64_t>(seed_base + (b + f + i * 11) % 97);
        synth_options so;
        so.bpm = bpm;
        so.fps = fps;
        so.start_s = start;
        so.choreography.num_phrases = phrases;
        so.choreography.seed = seed;
        so.choreography.rhythm_change_probability = rhythm_change;
        so.choreography.symmetry_switch_probability = symmetry_switch;
        so.jitter_deg = jitter;
        so.wobble_beats = wobble;
        so.behind_beat_s = behind;
        result<synth_dance> d = synthesize_dance(so);
        if (!d) {
          std::fprintf(stderr, "synth: %s\n", d.error().message.c_str());
          return 1;
        }
        // The CLI reads the BVH text: round-trip it so that the sweep sees the same numbers.
        result<std::string> text = to_bvh_string(d->dance, frame_range{0, d->dance.num_frames});
        if (!text) return 1;
        result<motion> m = parse_bvh(*text, "synth");
        if (!m) return 1;
        const auto t0 = std::chrono::steady_clock::now();
        result<rhythm_estimate> r = estimate_rhythm(*m);
        time_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        ++total;
        if (!r) {
          std::printf("| %.0f | %.0f | %llu | error: %s |\n", bpm, fps, static_cast<unsigned long long>(seed),
                      r.error().message.c_str());
          continue;
        }
        const double err = (r->bpm / bpm - 1.0) * 100.0;
        const bool ok = std::abs(err) <= 2.0;
        const double c0 = (r->count0_s - so.start_s) * bpm / 60.0;
        const bool cok = ok && std::abs(c0) <= 0.25;
        octave_ok += ok ? 1 : 0;
        c0_ok += cok ? 1 : 0;
        half_beat += ok && std::abs(std::abs(c0) - 0.5) <= 0.25 ? 1 : 0;
        if (!quiet || !ok || !cok) {
          std::printf("| %.0f | %.0f | %llu | %.2f | %.2f | %s | %.2f | %.3f |\n", bpm, fps,
                      static_cast<unsigned long long>(seed), r->bpm, err, ok ? "yes" : "NO", c0, r->dance_start_s);
        }
        if (!grep.empty()) {
          std::printf("  %.0f %.0f %llu ok=%d c0=%.2f", bpm, fps, static_cast<unsigned long long>(seed), ok ? 1 : 0, c0);
          for (const std::string& n : r->notes) {
            if (n.find(grep) != std::string::npos) std::printf(" | %s", n.c_str());
          }
          std::printf("\n");
        }
        if (notes && (!ok || !cok)) {
          for (const std::string& n : r->notes) std::printf("    %s\n", n.c_str());
        }
      }
    }
  }
  std::printf("\nSummary (jitter %.2f deg, wobble %.3f beats, behind %.3f s, count 0 at %.2f s, %d phrases): tempo within 2 %% "
              "(octave right) on %d of %d; count 0 within 1/4 beat on %d of %d (half a beat off: %d); "
              "estimate time %.2f s\n",
              jitter, wobble, behind, start, phrases, octave_ok, total, c0_ok, total, half_beat, time_s);
  return 0;
}
