#include "dancecut/eval/evaluate.h"

#include <algorithm>
#include <cassert>
#include <charconv>
#include <cmath>
#include <set>

#include "dancecut/core/format.h"

namespace dancecut {

namespace {

double local_beat_s(std::span<const double> times, std::size_t k) {
  if (times.size() < 2) return 0.5;
  if (k + 1 < times.size()) return times[k + 1] - times[k];
  return times[k] - times[k - 1];
}

// Sorted by count, one point per count (the first time given for a count is kept).
std::vector<boundary_point> unique_by_count(std::span<const boundary_point> points) {
  std::vector<boundary_point> v(points.begin(), points.end());
  std::stable_sort(v.begin(), v.end(), [](const boundary_point& a, const boundary_point& b) { return a.count < b.count; });
  v.erase(std::unique(v.begin(), v.end(),
                      [](const boundary_point& a, const boundary_point& b) { return a.count == b.count; }),
          v.end());
  return v;
}

}  // namespace

std::string count_tolerance_name(int counts) {
  return counts == 0 ? std::string("count_exact") : "count_pm" + std::to_string(counts);
}

std::string time_window_name(double window_s) { return "time_" + format_number(window_s) + "s"; }

std::int64_t nearest_count(std::span<const double> count_times_s, double time_s) {
  assert(!count_times_s.empty());
  const auto it = std::lower_bound(count_times_s.begin(), count_times_s.end(), time_s);
  if (it == count_times_s.begin()) return 0;
  if (it == count_times_s.end()) return static_cast<std::int64_t>(count_times_s.size()) - 1;
  const std::int64_t hi = it - count_times_s.begin();
  // Ties go to the later count.
  return (time_s - *(it - 1) < *it - time_s) ? hi - 1 : hi;
}

result<std::vector<boundary_point>> resolve_truth(std::span<const truth_entry> entries,
                                                  std::span<const double> count_times_s,
                                                  std::string_view source) {
  assert(!count_times_s.empty());
  const std::int64_t n = static_cast<std::int64_t>(count_times_s.size());
  std::vector<boundary_point> out;
  out.reserve(entries.size());
  for (const truth_entry& e : entries) {
    boundary_point p;
    if (e.has_count()) {
      if (e.count >= n) {
        error err = make_error(error_code::range,
                               "count " + std::to_string(e.count) + " is past the grid's last count " +
                                   std::to_string(n - 1) + " (" + format_number(count_times_s.back()) +
                                   " s); expected a count in 0.." + std::to_string(n - 1) +
                                   " (check --bpm / --start, or that the truth belongs to this dance)");
        err.file = std::string(source);
        err.line = e.line;
        return err;
      }
      p.count = e.count;
      p.time_s = count_times_s[static_cast<std::size_t>(e.count)];
    } else {
      const double lo = count_times_s.front() - local_beat_s(count_times_s, 0);
      const double hi = count_times_s.back() + local_beat_s(count_times_s, count_times_s.size() - 1);
      if (e.time_s < lo || e.time_s > hi) {
        error err = make_error(error_code::range,
                               "time " + format_number(e.time_s) + " s lies more than a beat outside the count grid (" +
                                   format_number(count_times_s.front()) + " s to " +
                                   format_number(count_times_s.back()) + " s); expected a time inside the dance");
        err.file = std::string(source);
        err.line = e.line;
        return err;
      }
      p.count = nearest_count(count_times_s, e.time_s);
      p.time_s = e.time_s;
    }
    out.push_back(p);
  }
  return out;
}

boundary_evaluation evaluate_boundaries(std::span<const boundary_point> truth,
                                        std::span<const boundary_point> predicted, std::int64_t first_count,
                                        std::int64_t last_count, const eval_tolerances& tolerances) {
  boundary_evaluation ev;
  ev.first_count = first_count;
  ev.last_count = last_count;
  ev.trimmed = tolerances.trim_ends;
  auto keep = [&](const boundary_point& p) {
    return !tolerances.trim_ends || (p.count > first_count && p.count < last_count);
  };
  for (const boundary_point& p : unique_by_count(truth)) {
    if (keep(p)) ev.truth.push_back(p);
  }
  for (const boundary_point& p : unique_by_count(predicted)) {
    if (keep(p)) ev.predicted.push_back(p);
  }
  std::vector<double> ref_counts, est_counts, ref_times, est_times;
  for (const boundary_point& p : ev.truth) {
    ref_counts.push_back(static_cast<double>(p.count));
    ref_times.push_back(p.time_s);
  }
  for (const boundary_point& p : ev.predicted) {
    est_counts.push_back(static_cast<double>(p.count));
    est_times.push_back(p.time_s);
  }
  for (int c : tolerances.counts) {
    tolerance_result r;
    r.name = count_tolerance_name(c);
    r.unit = "count";
    r.value = c;
    r.score = score_detection(ref_counts, est_counts, static_cast<double>(c));
    ev.results.push_back(r);
  }
  for (double w : tolerances.windows_s) {
    tolerance_result r;
    r.name = time_window_name(w);
    r.unit = "s";
    r.value = w;
    r.score = score_detection(ref_times, est_times, w);
    ev.results.push_back(r);
  }
  std::set<std::int64_t> est_set, ref_set;
  for (const boundary_point& p : ev.predicted) est_set.insert(p.count);
  for (const boundary_point& p : ev.truth) ref_set.insert(p.count);
  for (const boundary_point& p : ev.truth) {
    if (!est_set.count(p.count)) ev.missed.push_back(p.count);
  }
  for (const boundary_point& p : ev.predicted) {
    if (!ref_set.count(p.count)) ev.extra.push_back(p.count);
  }
  return ev;
}

}  // namespace dancecut
