#include "dancecut/features/symmetry.h"

#include <cassert>
#include <cmath>
#include <queue>
#include <tuple>

namespace dancecut {

void symmetry_states(std::span<const double> left_deg, std::span<const double> right_deg, double threshold_deg,
                     std::span<std::uint8_t> out) {
  assert(left_deg.size() == right_deg.size() && right_deg.size() == out.size());
  for (std::size_t i = 0; i < out.size(); ++i)
    out[i] = std::abs(left_deg[i] - right_deg[i]) < threshold_deg ? std::uint8_t{1} : std::uint8_t{0};
}

void clean_short_runs(std::span<const std::uint8_t> in, std::size_t min_run_frames, std::span<std::uint8_t> out) {
  assert(in.size() == out.size());
  const std::size_t n = in.size();
  struct run {
    std::size_t start, length;
    std::uint8_t state;
    std::ptrdiff_t prev, next;
    bool alive;
  };
  std::vector<run> runs;
  for (std::size_t i = 0; i < n;) {
    std::size_t j = i + 1;
    while (j < n && in[j] == in[i]) ++j;
    const auto idx = static_cast<std::ptrdiff_t>(runs.size());
    runs.push_back({i, j - i, in[i], idx - 1, idx + 1, true});
    i = j;
  }
  if (!runs.empty()) runs.back().next = -1;
  if (in.data() != out.data())
    for (std::size_t i = 0; i < n; ++i) out[i] = in[i];
  if (runs.size() <= 1 || min_run_frames <= 1) return;

  // Min-heap of (length, start, index); entries go stale when their run changes or dies.
  using entry = std::tuple<std::size_t, std::size_t, std::ptrdiff_t>;
  std::priority_queue<entry, std::vector<entry>, std::greater<>> heap;
  for (std::size_t r = 0; r < runs.size(); ++r)
    if (runs[r].length < min_run_frames) heap.emplace(runs[r].length, runs[r].start, static_cast<std::ptrdiff_t>(r));
  std::size_t alive = runs.size();
  while (!heap.empty() && alive > 1) {
    const auto [len, start, idx] = heap.top();
    heap.pop();
    run& r = runs[static_cast<std::size_t>(idx)];
    if (!r.alive || r.length != len || r.start != start) continue;  // stale
    // Flip r: it takes its neighbours' state and merges with them into one run.
    r.state = static_cast<std::uint8_t>(r.state ? 0 : 1);
    if (r.prev >= 0) {
      run& p = runs[static_cast<std::size_t>(r.prev)];
      r.start = p.start;
      r.length += p.length;
      r.prev = p.prev;
      p.alive = false;
      --alive;
      if (r.prev >= 0) runs[static_cast<std::size_t>(r.prev)].next = idx;
    }
    if (r.next >= 0) {
      run& q = runs[static_cast<std::size_t>(r.next)];
      r.length += q.length;
      r.next = q.next;
      q.alive = false;
      --alive;
      if (r.next >= 0) runs[static_cast<std::size_t>(r.next)].prev = idx;
    }
    if (r.length < min_run_frames && alive > 1) heap.emplace(r.length, r.start, idx);
  }
  for (const run& r : runs)
    if (r.alive)
      for (std::size_t i = r.start; i < r.start + r.length; ++i) out[i] = r.state;
}

std::vector<std::size_t> state_switches(std::span<const std::uint8_t> states) {
  std::vector<std::size_t> out;
  for (std::size_t i = 1; i < states.size(); ++i)
    if (states[i] != states[i - 1]) out.push_back(i);
  return out;
}

}  // namespace dancecut
