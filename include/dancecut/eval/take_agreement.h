// Agreement across takes of one choreography (docs/evaluation.md, "Agreement across takes").
//
// Several dancers performing the same choreography together (the Perfume trio), or one dancer's
// takes on the same count grid, should be cut on the same counts: a cut that lands on count 20 for
// one dancer and on 21 for another says more about the method than about the dance. This scores
// the boundaries of two or more takes against each other and lists the counts where they
// disagree, with what each take's cues said there, so a user sees why.
//
//   std::vector<take_boundaries> takes = {{"aachan", {8, 14, 16}, scores_a, cues_a}, ...};
//   take_agreement ag = measure_take_agreement(takes, {1, 119, {8, 16, 24, ...}});
//
// Measures, over the counts in [first_count, last_count] but those in `left_out` (the phrase
// starts: rule 1 puts a boundary on every one of them for every take, so they would only inflate
// the agreement):
//  - per pair of takes, F1 of their boundaries at the exact count and within one count, with the
//    one-to-one maximum matching of boundary_match.h (symmetric: either take may be the truth);
//  - their mean over the pairs, and Fleiss' kappa over the counts (annotators.h: every take is a
//    rater of "a unit starts here");
//  - the disagreements: every count some but not all takes marked, with each take's mark, score
//    and cues there and whether it marked a neighbouring count instead.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "dancecut/core/error.h"
#include "dancecut/eval/boundary_match.h"

namespace dancecut {

// One take's boundaries on the shared count grid, and (optionally) what its method saw per count.
struct take_boundaries {
  std::string name;                  // e.g. the file name
  std::vector<std::int64_t> counts;  // boundary counts (any order, duplicates ignored)
  std::vector<double> count_scores;  // per count of the grid (empty when unknown)
  std::vector<std::uint32_t>
      count_cues;  // per count: the cue bits (segmentation.h `cue`; empty when unknown)
};

// Which counts are scored.
struct take_agreement_options {
  std::int64_t first_count = 1;  // first count scored (the grid's count 0 is every cut's start)
  std::int64_t last_count = 0;   // last count scored (inclusive)
  // Counts left out (the phrase starts, count_grid::is_phrase_start: rule 1 marks every one of
  // them in every take, so they would only inflate the agreement). Any order.
  std::vector<std::int64_t> left_out;
};

struct take_pair_score {
  std::size_t a = 0, b = 0;  // take indices, a < b
  detection_score exact;     // a's boundaries taken as the reference of b's
  detection_score pm1;       // within one count
  double f1_exact = 0.0;     // 1 when neither take has a boundary in the scored counts
  double f1_pm1 = 0.0;
};

// What one take did at a disputed count.
struct take_at_count {
  bool marked = false;     // a boundary here
  bool neighbour = false;  // no boundary here, but one on the count before or after
  double score = 0.0;      // the method's score here (NaN when the take carries none)
  std::uint32_t cues = 0;  // the cues here (0 when the take carries none)
};

struct take_disagreement {
  std::int64_t count = 0;
  std::size_t marked = 0;            // how many takes marked it
  std::vector<take_at_count> takes;  // per take, in input order
};

struct take_agreement {
  std::vector<std::string> takes;
  take_agreement_options options;
  std::size_t counts = 0;               // counts scored
  std::vector<std::size_t> boundaries;  // per take: boundaries in the scored counts
  std::vector<take_pair_score> pairs;   // every pair a < b
  double mean_f1_exact = 0.0, mean_f1_pm1 = 0.0;
  double fleiss_kappa = 0.0;                     // NaN when every count was rated alike by every take
  std::vector<std::int64_t> agreed;              // counts every take marked
  std::vector<take_disagreement> disagreements;  // counts some but not all takes marked, in order
};

// Scores the takes against each other. Fails with error_code::usage for fewer than 2 takes or an
// empty count range, error_code::range for count_scores / count_cues that do not cover last_count.
result<take_agreement> measure_take_agreement(std::span<const take_boundaries> takes,
                                              const take_agreement_options& options);

}  // namespace dancecut
