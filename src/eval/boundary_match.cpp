#include "dancecut/eval/boundary_match.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <numeric>

namespace dancecut {

detection_score make_detection_score(std::size_t hits, std::size_t num_reference, std::size_t num_estimated) {
  detection_score s;
  s.hits = hits;
  s.num_reference = num_reference;
  s.num_estimated = num_estimated;
  if (num_reference == 0 || num_estimated == 0) return s;  // mir_eval: 0, 0, 0
  s.precision = static_cast<double>(hits) / static_cast<double>(num_estimated);
  s.recall = static_cast<double>(hits) / static_cast<double>(num_reference);
  s.f1 = s.precision + s.recall > 0.0 ? 2.0 * s.precision * s.recall / (s.precision + s.recall) : 0.0;
  return s;
}

std::vector<std::pair<std::size_t, std::size_t>> match_boundaries(std::span<const double> reference,
                                                                  std::span<const double> estimated,
                                                                  double window) {
  assert(window >= 0.0);
  constexpr double k_slack = 1e-9;  // times computed two ways (60 / bpm sums) differ in the last bits
  std::vector<std::size_t> ri(reference.size()), ei(estimated.size());
  std::iota(ri.begin(), ri.end(), std::size_t{0});
  std::iota(ei.begin(), ei.end(), std::size_t{0});
  std::stable_sort(ri.begin(), ri.end(), [&](std::size_t a, std::size_t b) { return reference[a] < reference[b]; });
  std::stable_sort(ei.begin(), ei.end(), [&](std::size_t a, std::size_t b) { return estimated[a] < estimated[b]; });
  // Greedy sweep: optimal for windows on a line. If the earliest unmatched estimate is before the
  // earliest reference's window it is before every later reference's window too: drop it. If it
  // is after the window, no later estimate can reach this reference: drop the reference. Else
  // pairing them is never worse than any other choice (exchange argument).
  std::vector<std::pair<std::size_t, std::size_t>> pairs;
  std::size_t i = 0, j = 0;
  while (i < ri.size() && j < ei.size()) {
    const double r = reference[ri[i]];
    const double e = estimated[ei[j]];
    if (e < r - window - k_slack) {
      ++j;
    } else if (e > r + window + k_slack) {
      ++i;
    } else {
      pairs.emplace_back(ri[i], ei[j]);
      ++i;
      ++j;
    }
  }
  return pairs;
}

detection_score score_detection(std::span<const double> reference, std::span<const double> estimated,
                                double window) {
  return make_detection_score(match_boundaries(reference, estimated, window).size(), reference.size(),
                              estimated.size());
}

}  // namespace dancecut
