// Scoring predicted choreography boundaries against truth, by count and by time.
//
// Tolerances (docs/evaluation.md): by count, exact and within +-1 count (a predicted boundary one
// count late is the paper's most common error, Okada et al. 2015 section 5.2); by time, 0.5 s and
// 3 s, the two windows of music-structure boundary evaluation (MIREX; mir_eval.segment.detection,
// MSAF HitRate_0.5 / HitRate_3). Every tolerance uses the same one-to-one maximum matching
// (boundary_match.h). The first and the last count of the grid are left out of both truth and
// prediction before matching (every segmentation starts and ends there, so they would only
// inflate the score), as mir_eval does with trim=True.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "dancecut/core/error.h"
#include "dancecut/eval/boundary_match.h"
#include "dancecut/eval/truth.h"

namespace dancecut {

// A boundary on the count grid: its count and its time.
struct boundary_point {
  std::int64_t count = 0;  // 0-based count index
  double time_s = 0.0;     // seconds from motion frame 0
};

// The tolerances to score at.
struct eval_tolerances {
  std::vector<int> counts = {0, 1};           // +-counts; 0 = the exact count
  std::vector<double> windows_s = {0.5, 3.0};  // +-seconds
  bool trim_ends = true;                      // leave out the grid's first and last count
};

// The score at one tolerance.
struct tolerance_result {
  std::string name;   // "count_exact", "count_pm1", "time_0.5s", "time_3s"
  std::string unit;   // "count" or "s"
  double value = 0;   // the tolerance in that unit
  detection_score score;
};

struct boundary_evaluation {
  std::int64_t first_count = 0;  // grid count left out at the start (when trimmed)
  std::int64_t last_count = 0;   // grid count left out at the end (when trimmed)
  bool trimmed = true;
  std::vector<boundary_point> truth;      // scored truth, sorted by count, duplicates merged
  std::vector<boundary_point> predicted;  // scored predictions, sorted by count, duplicates merged
  std::vector<tolerance_result> results;  // in eval_tolerances order: counts first, then windows
  std::vector<std::int64_t> missed;       // truth counts without an exact-count match
  std::vector<std::int64_t> extra;        // predicted counts without an exact-count match
};

// Name of a count tolerance: "count_exact" for 0, "count_pm<n>" otherwise.
std::string count_tolerance_name(int counts);
// Name of a time window: "time_0.5s", "time_3s".
std::string time_window_name(double window_s);

// The nearest count of `count_times_s` (increasing) to `time_s`; ties go to the later count.
// Expects a non-empty grid.
std::int64_t nearest_count(std::span<const double> count_times_s, double time_s);

// Puts truth entries on the grid (count_times_s: time of every count, increasing, non-empty):
// a count gets its grid time, a time gets its nearest count. Fails with error_code::range, naming
// source:line, for a count past the grid's last count or a time more than one beat outside the
// grid.
result<std::vector<boundary_point>> resolve_truth(std::span<const truth_entry> entries,
                                                  std::span<const double> count_times_s,
                                                  std::string_view source);

// Scores `predicted` against `truth`. first_count / last_count are the grid's ends (0 and the
// number of counts - 1); with tolerances.trim_ends, points at or outside them are left out.
boundary_evaluation evaluate_boundaries(std::span<const boundary_point> truth,
                                        std::span<const boundary_point> predicted, std::int64_t first_count,
                                        std::int64_t last_count, const eval_tolerances& tolerances = {});

}  // namespace dancecut
