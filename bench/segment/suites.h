// The synthetic suites of bench/segment/cue_suite.cpp's modes (docs/evaluation.md "Wider
// vocabulary"), one home for their seeds and noise: cue_suite and landing_check read them.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "dancecut/eval/synth_suite.h"

namespace dancecut::bench {

inline std::vector<std::uint64_t> range(std::uint64_t a, int n) {
  std::vector<std::uint64_t> v;
  for (int i = 0; i < n; ++i) v.push_back(a + static_cast<std::uint64_t>(i));
  return v;
}

inline std::vector<synth_suite> suites(const std::string& which) {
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
  // More tuning seeds (chosen on too, never reported as held out): the kinds with few unit starts
  // per suite (feet: 17-26) need more dances to tell a change of one or two hits from noise.
  if (which == "tunex") {
    add("tunex wide clean (seeds 1025-1048)", move_family::wide, 1025, 24, 0, 0, 0);
    add("tunex wide noisy (seeds 1125-1172)", move_family::wide, 1125, 48, 1.0, 0.05, 0.0);
    add("tunex wide heavy (seeds 1301-1324)", move_family::wide, 1301, 24, 1.5, 0.1, 0.04);
  }
  // Still more tuning seeds (2026-12-24; the texture's held-median rule was tuned on these too).
  // Classic tuning seeds (2026-12-24 evening): `tune` has only 12 classic dances.
  if (which == "tunex3")
    add("tunex3 classic noisy (seeds 1501-1548)", move_family::classic, 1501, 48, 1.0, 0.05, 0.03);
  // Still more tuning seeds (2026-12-24 night), added with the tuning family's close figure pair
  // (forward_point_hold <-> forward_point_sway, docs/synth.md): the pair is one in about 20 figure
  // changes, so a choice of the arm shape's step needs more dances than tune..tunex3 hold.
  if (which == "tunex4") {
    add("tunex4 wide noisy (seeds 1601-1696)", move_family::wide, 1601, 96, 1.0, 0.05, 0.0);
    add("tunex4 wide heavy (seeds 1701-1748)", move_family::wide, 1701, 48, 1.5, 0.1, 0.04);
  }
  if (which == "tunex2")
    add("tunex2 wide noisy (seeds 1401-1496)", move_family::wide, 1401, 96, 1.0, 0.05, 0.0);
  if (which == "heldout" || which == "all") {
    add("held-out wide noisy (seeds 1-24)", move_family::wide, 1, 24, 1.0, 0.05, 0.0);
    add("held-out wide_b noisy (seeds 1-24)", move_family::wide_b, 1, 24, 1.0, 0.05, 0.0);
    add("held-out wide heavy (seeds 101-124)", move_family::wide, 101, 24, 1.5, 0.1, 0.04);
    add("held-out wide_b heavy (seeds 101-124)", move_family::wide_b, 101, 24, 1.5, 0.1, 0.04);
    add("held-out classic noisy (seeds 101-106)", move_family::classic, 101, 6, 1.0, 0.05, 0.03);
  }
  // Held-out seeds no one had read before 2026-12-24 (the seeds of `heldout` had been read for
  // misses in earlier sessions): reported only. `fresh` was read once since (a miss there pointed
  // to the texture's held-median rule, then chosen on the tuning seeds); `fresh2` had never been
  // run when the defaults of 2026-12-24 were fixed.
  const auto fresh = [&](const std::string& name, std::uint64_t noisy, std::uint64_t heavy,
                         std::uint64_t classic) {
    const auto seeds = [](std::uint64_t a, int n) {
      return " (seeds " + std::to_string(a) + "-" + std::to_string(a + static_cast<std::uint64_t>(n) - 1) +
             ")";
    };
    add(name + " wide noisy" + seeds(noisy, 24), move_family::wide, noisy, 24, 1.0, 0.05, 0.0);
    add(name + " wide_b noisy" + seeds(noisy, 24), move_family::wide_b, noisy, 24, 1.0, 0.05, 0.0);
    add(name + " wide heavy" + seeds(heavy, 24), move_family::wide, heavy, 24, 1.5, 0.1, 0.04);
    add(name + " wide_b heavy" + seeds(heavy, 24), move_family::wide_b, heavy, 24, 1.5, 0.1, 0.04);
    add(name + " classic noisy" + seeds(classic, 6), move_family::classic, classic, 6, 1.0, 0.05, 0.03);
  };
  if (which == "fresh") fresh("fresh", 201, 301, 201);
  if (which == "fresh2") fresh("fresh2", 401, 601, 401);
  // Never run before the defaults of 2026-12-24 evening (the landing pattern) were fixed; run once
  // with them (docs/evaluation.md "The landing pattern").
  if (which == "fresh3") fresh("fresh3", 701, 801, 701);
  return s;
}

}  // namespace dancecut::bench
