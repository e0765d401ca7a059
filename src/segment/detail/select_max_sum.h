// segment_options::select_by_sum's dynamic programme (segmentation.cpp), declared here for its
// tests.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace dancecut::detail {

// The counts select_by_sum chooses, one flag per count of `scores`: the set with the largest sum
// of (score - threshold) over counts whose score reaches `threshold`, every two chosen counts at
// least `gap` apart (gap >= 1) and `gap` from every phrase start. The phrase starts (count
// indices; any order, any spacing) are boundaries already and never chosen. A count whose score
// equals the threshold adds nothing and is not chosen.
std::vector<std::uint8_t> select_max_sum(std::span<const double> scores,
                                         std::span<const std::size_t> phrase_starts, std::size_t gap,
                                         double threshold);

}  // namespace dancecut::detail
