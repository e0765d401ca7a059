// Several annotators: their truth files merged into the annotator form that `eval` scores at the
// levels all / majority / any (truth.h), and how much they agree with each other, count by count.
//
//   std::vector<truth_file> files = {*read_truth_file("a.txt"), *read_truth_file("b.txt")};
//   auto merged = merge_annotators(files, grid.times_s());   // one 0/1 column per annotator
//   annotator_agreement ag = measure_agreement(*merged, 1, grid.size() - 2);
//
// Agreement (docs/evaluation.md):
//  - pairwise F1 at the exact count: for annotators A and B, 2 |A and B| / (|A| + |B|) (symmetric:
//    either one taken as the truth of the other);
//  - Fleiss' kappa over counts (Fleiss 1971, "Measuring nominal scale agreement among many raters",
//    Psychological Bulletin 76(5)): every count is a subject rated "a new unit starts here" or not
//    by every annotator; kappa = (P - Pe) / (1 - Pe) with P the mean per-count agreement and Pe the
//    agreement expected by chance from the two categories' shares. NaN when Pe = 1 (every count
//    rated alike by everyone: agreement is total and kappa undefined).
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "dancecut/core/error.h"
#include "dancecut/eval/truth.h"

namespace dancecut {

// Merges list truths (one per annotator) into one annotated truth with a row for every count of
// the grid and a 0/1 column per annotator, named by each file's `# annotator:` line (else its
// source). Times are put on their nearest count (resolve_truth). An annotated (CSV) file adds its
// columns. Fails with error_code::usage for fewer than 2 annotators in all, error_code::value when
// the files carry different `# content_hash:` lines (annotations of different takes), and with
// resolve_truth's errors.
result<truth_file> merge_annotators(std::span<const truth_file> files, std::span<const double> count_times_s);

struct pairwise_agreement {
  std::size_t a = 0, b = 0;                        // annotator indices
  std::size_t a_marks = 0, b_marks = 0, both = 0;  // counts marked by a, by b, by both
  double f1 = 0.0;  // 2 both / (a_marks + b_marks); 1 when neither marked anything
};

struct annotator_agreement {
  std::vector<std::string> annotators;
  std::size_t counts = 0;                 // counts (subjects) rated
  std::vector<pairwise_agreement> pairs;  // every pair a < b
  double mean_pairwise_f1 = 0.0;
  double observed = 0.0;      // Fleiss' P: mean per-count agreement
  double expected = 0.0;      // Fleiss' Pe: chance agreement
  double fleiss_kappa = 0.0;  // (P - Pe) / (1 - Pe); NaN when Pe = 1
};

// Fleiss' kappa from per-subject category counts (`marked[i]` of `raters` raters put subject i
// in category "marked", the others in "not marked"). Fills observed, expected and fleiss_kappa of
// `out`. Expects raters >= 2.
void fleiss_kappa_two_categories(std::span<const std::size_t> marked, std::size_t raters,
                                 annotator_agreement& out);

// The agreement of an annotated truth over its rows whose count lies in [first_count, last_count].
annotator_agreement measure_agreement(const truth_file& annotated, std::int64_t first_count,
                                      std::int64_t last_count);

}  // namespace dancecut
