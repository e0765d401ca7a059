// Arm symmetry states and their switches (Okada et al. 2015, section 4.2).
//
// Per frame, the arms are symmetric when |left elbow angle - right elbow angle| is under a
// threshold. Runs of one state shorter than alpha frames are noise and take the other state;
// each remaining switch between states is a segmentation candidate.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace dancecut {

// out[i] = 1 when |left[i] - right[i]| < threshold_deg, else 0. Expects equal sizes.
void symmetry_states(std::span<const double> left_deg, std::span<const double> right_deg, double threshold_deg,
                     std::span<std::uint8_t> out);

// Cleans short runs: every run of equal values shorter than `min_run_frames` is flipped to the
// other state (and so merges with its neighbours), shortest run first, the earlier one first
// among equal lengths, until every run is at least `min_run_frames` long or one run is left.
// Shortest-first makes the result independent of scan direction: a lone glitch inside a long run
// disappears, and a burst of alternating short runs is absorbed into whichever side surrounds it
// before it can flip a longer run. Runs touching either end of the signal are cleaned the same
// way. `in` and `out` may be the same span. O(n + r log r) for r runs.
void clean_short_runs(std::span<const std::uint8_t> in, std::size_t min_run_frames, std::span<std::uint8_t> out);

// Frames i (i >= 1) where states[i] != states[i - 1]: the first frame of each new state.
std::vector<std::size_t> state_switches(std::span<const std::uint8_t> states);

}  // namespace dancecut
