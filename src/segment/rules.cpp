#include "dancecut/segment/rules.h"

#include <algorithm>
#include <cmath>

#include "dancecut/core/time.h"

namespace dancecut {

namespace {
void sort_unique(std::vector<std::size_t>& v) {
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
}
}  // namespace

std::vector<std::size_t> phrase_start_counts(const count_grid& grid) {
  std::vector<std::size_t> out;
  for (std::size_t k = 0; k < grid.size(); ++k)
    if (grid.is_phrase_start(k)) out.push_back(k);
  return out;
}

std::vector<std::size_t> snap_frames_to_counts(std::span<const std::size_t> frames, const count_grid& grid,
                                               double beta_beats) {
  std::vector<std::size_t> out;
  for (std::size_t f : frames) {
    const std::int64_t k = grid.snap_frame(static_cast<std::int64_t>(f), beta_beats);
    if (k >= 0) out.push_back(static_cast<std::size_t>(k));
  }
  sort_unique(out);
  return out;
}

std::vector<landing> rhythm_landings(std::span<const std::size_t> left_frames, std::span<const std::size_t> right_frames,
                                     const count_grid& grid, double beta_beats, double merge_beats,
                                     double tolerance_beats) {
  std::vector<landing> all;
  all.reserve(left_frames.size() + right_frames.size());
  const double dt = grid.frame_time_s();
  for (int foot = 0; foot < 2; ++foot)
    for (std::size_t f : foot == 0 ? left_frames : right_frames) {
      landing l;
      l.frame = f;
      l.foot = foot;
      l.time_s = time_at(static_cast<std::int64_t>(f), dt);
      if (!grid.empty()) {
        l.count = grid.snap(l.time_s, beta_beats);
        if (l.count >= 0) l.time_s = grid.time_s(static_cast<std::size_t>(l.count));
      }
      all.push_back(l);
    }
  std::stable_sort(all.begin(), all.end(), [](const landing& a, const landing& b) {
    return a.time_s < b.time_s || (a.time_s == b.time_s && a.frame < b.frame);
  });
  std::vector<landing> merged;
  for (const landing& l : all) {
    if (!merged.empty() && !grid.empty()) {
      landing& p = merged.back();
      const double beat = grid.beat_s(grid.nearest_count(l.time_s));
      if (l.time_s - p.time_s <= merge_beats * beat + 1e-9) {
        if (p.foot != l.foot) p.foot = 2;
        if (p.count < 0 && l.count >= 0) {  // prefer the landing that sits on a count
          p.count = l.count;
          p.time_s = l.time_s;
          p.frame = l.frame;
        }
        continue;
      }
    }
    merged.push_back(l);
  }
  for (std::size_t i = 1; i + 1 < merged.size(); ++i) {
    const double before = merged[i].time_s - merged[i - 1].time_s;
    const double after = merged[i + 1].time_s - merged[i].time_s;
    const double beat = grid.empty() ? 0.0 : grid.beat_s(grid.nearest_count(merged[i].time_s));
    merged[i].even = std::abs(before - after) <= tolerance_beats * beat + 1e-9;
  }
  return merged;
}

std::vector<std::size_t> even_rhythm_counts(std::span<const landing> landings) {
  std::vector<std::size_t> out;
  for (const landing& l : landings)
    if (l.even && l.count >= 0) out.push_back(static_cast<std::size_t>(l.count));
  sort_unique(out);
  return out;
}

std::vector<std::size_t> remove_counts(std::span<const std::size_t> counts, std::span<const std::size_t> removed) {
  std::vector<std::size_t> out;
  for (std::size_t k : counts)
    if (!std::binary_search(removed.begin(), removed.end(), k)) out.push_back(k);
  return out;
}

std::vector<std::size_t> nearest_counts(std::span<const std::size_t> frames, const count_grid& grid) {
  std::vector<std::size_t> out;
  if (grid.empty()) return out;
  for (std::size_t f : frames) out.push_back(grid.nearest_count(time_at(static_cast<std::int64_t>(f), grid.frame_time_s())));
  sort_unique(out);
  return out;
}

}  // namespace dancecut
