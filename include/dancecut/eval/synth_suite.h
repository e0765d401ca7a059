// Scoring a segmentation method on a set of synthetic dances (docs/evaluation.md): the harness
// behind the tuning / held-out tables, the test floors (tests/unit/integration) and
// bench/segment/cue_suite.
//
// A suite is a move family (synth/choreography.h), a list of seeds and a noise level; every seed
// gives one dance whose tempo and frame rate come from the seed, so a suite spans 95-150 BPM and
// 30-60 fps. Scores are pooled over the dances (hits, truth and predictions summed first).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "dancecut/core/error.h"
#include "dancecut/eval/boundary_match.h"
#include "dancecut/eval/kind_recall.h"
#include "dancecut/segment/segmentation.h"
#include "dancecut/synth/dancer.h"

namespace dancecut {

struct synth_suite {
  std::string name;
  move_family family = move_family::wide;
  std::vector<std::uint64_t> seeds;
  int num_phrases = 4;
  double jitter_deg = 0.0, wobble_beats = 0.0, behind_beat_s = 0.0;
};

// The dance of one seed of a suite: bpm 95 + (seed * 37 mod 56), fps 30 / 40 / 60 by seed mod 3,
// count 0 at 1.5 s.
synth_options suite_dance_options(const synth_suite& suite, std::uint64_t seed);

struct suite_score {
  detection_score exact;             // count-exact, grid ends left out (evaluate_boundaries)
  detection_score pm1;               // within one count
  std::vector<kind_recall> by_kind;  // inner unit starts, "all" first
  std::vector<std::string> misses;   // "seed 7 count 12 (feet)" for every missed inner start
  std::vector<std::string> extras;   // "seed 7 count 13" for every prediction on no boundary
};

// Synthesises, extracts features and segments every dance of the suite with `options`.
result<suite_score> score_synth_suite(const synth_suite& suite, const segment_options& options);

}  // namespace dancecut
