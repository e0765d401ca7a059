#include "dancecut/eval/kind_recall.h"

#include <algorithm>
#include <cstdlib>

namespace dancecut {

std::vector<std::string> split_changes(std::string_view s) {
  std::vector<std::string> out;
  std::size_t i = 0;
  while (i <= s.size()) {
    const std::size_t j = std::min(s.find(',', i), s.size());
    std::string_view k = s.substr(i, j - i);
    while (!k.empty() && k.front() == ' ') k.remove_prefix(1);
    while (!k.empty() && k.back() == ' ') k.remove_suffix(1);
    if (!k.empty() && k != "none") out.emplace_back(k);
    i = j + 1;
  }
  return out;
}

namespace {
kind_recall& row(std::vector<kind_recall>& rows, std::string_view kind) {
  for (kind_recall& r : rows)
    if (r.kind == kind) return r;
  rows.push_back({std::string(kind)});
  return rows.back();
}
}  // namespace

std::vector<kind_recall> recall_by_kind(std::span<const labelled_boundary> truth,
                                        std::span<const std::int64_t> predicted, int phrase_counts,
                                        int phrase_offset) {
  std::vector<kind_recall> rows;
  rows.push_back({"all"});
  std::vector<std::int64_t> pred(predicted.begin(), predicted.end());
  std::sort(pred.begin(), pred.end());
  const auto within = [&](std::int64_t c, std::int64_t tol) {
    const auto it = std::lower_bound(pred.begin(), pred.end(), c - tol);
    return it != pred.end() && *it <= c + tol;
  };
  for (const labelled_boundary& b : truth) {
    const std::int64_t p =
        phrase_counts > 0 ? ((b.count - phrase_offset) % phrase_counts + phrase_counts) % phrase_counts : 1;
    if (p == 0) continue;
    const bool exact = within(b.count, 0), near = within(b.count, 1);
    std::vector<std::string> kinds = split_changes(b.changes);
    kinds.insert(kinds.begin(), "all");
    for (const std::string& k : kinds) {
      kind_recall& r = row(rows, k);
      ++r.truth;
      r.hits += exact;
      r.hits_pm1 += near;
    }
  }
  return rows;
}

void accumulate(std::vector<kind_recall>& a, const std::vector<kind_recall>& b) {
  for (const kind_recall& r : b) {
    kind_recall& t = row(a, r.kind);
    t.truth += r.truth;
    t.hits += r.hits;
    t.hits_pm1 += r.hits_pm1;
  }
}

}  // namespace dancecut
