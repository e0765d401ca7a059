// One-to-one matching of boundaries within a tolerance, and precision / recall / F1.
//
// The matching is the one mir_eval.segment.detection uses (mir_eval/util.py match_events): a
// reference and an estimate may be paired when |ref - est| <= window, each at most once, and the
// number of pairs is the maximum over all such one-to-one pairings. On the real line this maximum
// is found exactly by one greedy sweep over both sorted lists (pair the earliest reference with
// the earliest estimate in its window; an estimate too early for this reference is too early for
// every later one, and vice versa), so no bipartite-matching search is needed: O(n log n).
#pragma once

#include <cstddef>
#include <span>
#include <utility>
#include <vector>

namespace dancecut {

// Precision, recall and F1 of a detection.
struct detection_score {
  std::size_t num_reference = 0;
  std::size_t num_estimated = 0;
  std::size_t hits = 0;
  double precision = 0.0;  // hits / num_estimated (0 when nothing was estimated)
  double recall = 0.0;     // hits / num_reference (0 when there is no reference)
  double f1 = 0.0;         // 2 P R / (P + R) (0 when P + R = 0)
};

// Builds the score from counts. As mir_eval.segment.detection, an empty reference or an empty
// estimate gives P = R = F = 0.
detection_score make_detection_score(std::size_t hits, std::size_t num_reference, std::size_t num_estimated);

// The pairs (index into reference, index into estimated) of a maximum one-to-one matching with
// |reference[i] - estimated[j]| <= window (+1e-9 slack for rounding of times). Inputs need not be
// sorted; indices refer to the inputs as given. window >= 0.
std::vector<std::pair<std::size_t, std::size_t>> match_boundaries(std::span<const double> reference,
                                                                  std::span<const double> estimated,
                                                                  double window);

// Matches and scores in one step.
detection_score score_detection(std::span<const double> reference, std::span<const double> estimated,
                                double window);

}  // namespace dancecut
