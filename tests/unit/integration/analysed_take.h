// A take analysed for the integration tests: one place for read (or synthesise) -> features ->
// count grid. A Perfume take (../shared/data/perfume) on the 130 BPM grid from 2.8 s
// (docs/perfume-results.md), or one dance of a synthetic suite (eval/synth_suite.h) on its own grid.
#pragma once

#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <utility>

#include "dancecut/bvh/reader.h"
#include "dancecut/eval/synth_suite.h"
#include "dancecut/features/feature_set.h"
#include "dancecut/segment/count_grid.h"
#include "dancecut/synth/dancer.h"

namespace dancecut::testing {

struct analysed_take {
  feature_set f;
  count_grid grid;  // 130 BPM, count 0 at 2.8 s
};

// Throws std::runtime_error naming the failed step (GoogleTest reports it as the test's failure).
inline analysed_take perfume_take(const std::filesystem::path& path) {
  const auto fail = [&](const std::string& step, const error& e) {
    throw std::runtime_error("perfume_take " + path.string() + ": " + step + " failed: " + e.describe());
  };
  result<motion> m = read_bvh_file(path.string());
  if (!m) fail("read_bvh_file", m.error());
  result<feature_set> f = extract_features(*m);
  if (!f) fail("extract_features", f.error());
  result<count_grid> g = count_grid::from_tempo(130.0, 2.8, m->frame_time_s, m->num_frames);
  if (!g) fail("count_grid::from_tempo", g.error());
  return {std::move(*f), std::move(*g)};
}

struct analysed_synth_take {
  synth_dance dance;
  feature_set f;
  count_grid grid;  // the dance's bpm from its start_s
};

namespace detail {
inline analysed_synth_take analyse(result<synth_dance> d, const synth_options& so, const std::string& what) {
  const auto fail = [&](const std::string& step, const error& e) {
    throw std::runtime_error(what + ": " + step + " failed: " + e.describe());
  };
  if (!d) fail("rendering", d.error());
  result<feature_set> f = extract_features(d->dance);
  if (!f) fail("extract_features", f.error());
  result<count_grid> g =
      count_grid::from_tempo(so.bpm, so.start_s, d->dance.frame_time_s, d->dance.num_frames);
  if (!g) fail("count_grid::from_tempo", g.error());
  return {std::move(*d), std::move(*f), std::move(*g)};
}
}  // namespace detail

// A suite of `family` with the heavy noise of docs/evaluation.md (1.5 deg jitter, 0.1 beat wobble,
// 40 ms behind), no seeds: for suite_take.
inline synth_suite heavy_suite(move_family family) {
  synth_suite s;
  s.family = family;
  s.jitter_deg = 1.5;
  s.wobble_beats = 0.1;
  s.behind_beat_s = 0.04;
  return s;
}

// The dance of `seed` in `suite` (suite_dance_options); throws like perfume_take.
inline analysed_synth_take suite_take(const synth_suite& suite, std::uint64_t seed) {
  const synth_options so = suite_dance_options(suite, seed);
  return detail::analyse(synthesize_dance(so), so, "suite_take seed " + std::to_string(seed));
}

// A given plan rendered with `so` (render_dance: a hand-made choreography); throws like perfume_take.
inline analysed_synth_take plan_take(const synth_options& so, choreography plan) {
  return detail::analyse(render_dance(so, std::move(plan)), so, "plan_take");
}

}  // namespace dancecut::testing
