// The building blocks of the segmentation methods, as small pure functions on counts and frames
// (Okada et al. 2015, sections 4.1-4.3), so each can be tested on hand-made inputs.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "dancecut/segment/count_grid.h"

namespace dancecut {

// Rule 1 (4.1): every phrase start of the grid (count k with (k - phrase_offset) mod
// phrase_length == 0), in increasing order.
std::vector<std::size_t> phrase_start_counts(const count_grid& grid);

// Rule 2's narrowing (4.2.2): each candidate frame within beta_beats local beats of a count becomes
// that count; the others are dropped. Sorted, without duplicates.
std::vector<std::size_t> snap_frames_to_counts(std::span<const std::size_t> frames, const count_grid& grid,
                                               double beta_beats);

// A foot landing as rule 3 (4.3.2) uses it: its frame, its time (moved onto the count when within
// beta, else its own), the count it was moved to (-1 when none), and whether the intervals
// before and after it are equal (an even rhythm: the landing is inside a segment).
struct landing {
  std::size_t frame = 0;
  int foot = 0;              // 0 left, 1 right, 2 both (merged)
  double time_s = 0.0;
  std::int64_t count = -1;
  bool even = false;
};

// Merges the landings of both feet (motion frames, each list sorted) in time order: each landing
// is moved onto its count when within beta_beats, landings then closer than merge_beats local
// beats are one event (both feet landing together: a jump), and a landing whose interval before
// equals its interval after within tolerance_beats local beats is marked even. The first and last
// landings have only one interval and are never even.
std::vector<landing> rhythm_landings(std::span<const std::size_t> left_frames, std::span<const std::size_t> right_frames,
                                     const count_grid& grid, double beta_beats, double merge_beats,
                                     double tolerance_beats);

// The counts of the even landings that were moved onto a count (rule 3's "inside a segment"),
// sorted, without duplicates. Landings left at their own time name no count and remove nothing.
std::vector<std::size_t> even_rhythm_counts(std::span<const landing> landings);

// Counts that are in `counts` but not in `removed` (both sorted).
std::vector<std::size_t> remove_counts(std::span<const std::size_t> counts, std::span<const std::size_t> removed);

// The count nearest to each frame (no tolerance: Shiratori's minima are "converted to the music's
// tempo", Okada et al. 5.2), sorted, without duplicates.
std::vector<std::size_t> nearest_counts(std::span<const std::size_t> frames, const count_grid& grid);

}  // namespace dancecut
