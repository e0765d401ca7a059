#include "dancecut/eval/annotators.h"

#include <cmath>
#include <limits>
#include <map>
#include <set>

#include "dancecut/core/content_hash.h"
#include "dancecut/eval/evaluate.h"

namespace dancecut {

result<truth_file> merge_annotators(std::span<const truth_file> files,
                                    std::span<const double> count_times_s) {
  truth_file out;
  out.annotated = true;
  std::vector<std::set<std::int64_t>> marks;  // per annotator
  std::string hash, hash_source;
  for (const truth_file& f : files) {
    out.source += (out.source.empty() ? "" : " + ") + f.source;
    if (!f.content_hash.empty()) {
      // Files written with different hash algorithms cannot be compared here (eval compares each
      // with the take).
      if (!hash.empty() && hash != f.content_hash &&
          content_hash_algorithm(hash) == content_hash_algorithm(f.content_hash)) {
        error e =
            make_error(error_code::value, "annotates the take " + f.content_hash + " but " + hash_source +
                                              " annotates " + hash + "; give the annotations of one take");
        e.file = f.source;
        return e;
      }
      hash = f.content_hash;
      hash_source = f.source;
    }
    if (f.annotated) {
      for (std::size_t a = 0; a < f.annotators.size(); ++a) {
        std::set<std::int64_t> m;
        for (std::size_t r = 0; r < f.row_counts.size(); ++r)
          if (f.votes[r][a] != 0) m.insert(f.row_counts[r]);
        marks.push_back(std::move(m));
        out.annotators.push_back(f.annotators[a]);
      }
      continue;
    }
    auto points = resolve_truth(f.entries, count_times_s, f.source);
    if (!points) return points.error();
    std::set<std::int64_t> m;
    for (const boundary_point& p : *points) m.insert(p.count);
    marks.push_back(std::move(m));
    out.annotators.push_back(f.annotator.empty() ? f.source : f.annotator);
  }
  if (marks.size() < 2) {
    return make_error(error_code::usage, "merging annotators needs at least 2 of them; found " +
                                             std::to_string(marks.size()) + " in " + out.source);
  }
  out.content_hash = hash;
  for (std::size_t k = 0; k < count_times_s.size(); ++k) {
    std::vector<std::uint8_t> row;
    for (const auto& m : marks) row.push_back(m.count(static_cast<std::int64_t>(k)) ? 1 : 0);
    out.row_counts.push_back(static_cast<std::int64_t>(k));
    out.votes.push_back(std::move(row));
    out.row_lines.push_back(0);
  }
  return out;
}

void fleiss_kappa_two_categories(std::span<const std::size_t> marked, std::size_t raters,
                                 annotator_agreement& out) {
  const double n = static_cast<double>(raters);
  const double subjects = static_cast<double>(marked.size());
  double p_sum = 0.0, marked_total = 0.0;
  for (const std::size_t m : marked) {
    const double yes = static_cast<double>(m), no = n - yes;
    p_sum += (yes * yes + no * no - n) / (n * (n - 1.0));
    marked_total += yes;
  }
  out.observed = subjects > 0.0 ? p_sum / subjects : 0.0;
  const double p_yes = subjects > 0.0 ? marked_total / (subjects * n) : 0.0;
  out.expected = p_yes * p_yes + (1.0 - p_yes) * (1.0 - p_yes);
  out.fleiss_kappa = out.expected < 1.0 ? (out.observed - out.expected) / (1.0 - out.expected)
                                        : std::numeric_limits<double>::quiet_NaN();
}

annotator_agreement measure_agreement(const truth_file& t, std::int64_t first_count,
                                      std::int64_t last_count) {
  annotator_agreement out;
  out.annotators = t.annotators;
  const std::size_t na = t.annotators.size();
  std::vector<std::size_t> per_count;
  std::vector<std::vector<std::uint8_t>> rows;
  for (std::size_t r = 0; r < t.row_counts.size(); ++r) {
    if (t.row_counts[r] < first_count || t.row_counts[r] > last_count) continue;
    std::size_t m = 0;
    for (const std::uint8_t v : t.votes[r]) m += v;
    per_count.push_back(m);
    rows.push_back(t.votes[r]);
  }
  out.counts = rows.size();
  double f1_sum = 0.0;
  for (std::size_t a = 0; a < na; ++a) {
    for (std::size_t b = a + 1; b < na; ++b) {
      pairwise_agreement p;
      p.a = a;
      p.b = b;
      for (const auto& row : rows) {
        p.a_marks += row[a];
        p.b_marks += row[b];
        p.both += row[a] & row[b];
      }
      p.f1 = p.a_marks + p.b_marks == 0
                 ? 1.0
                 : 2.0 * static_cast<double>(p.both) / static_cast<double>(p.a_marks + p.b_marks);
      f1_sum += p.f1;
      out.pairs.push_back(p);
    }
  }
  out.mean_pairwise_f1 = out.pairs.empty() ? 0.0 : f1_sum / static_cast<double>(out.pairs.size());
  if (na >= 2) fleiss_kappa_two_categories(per_count, na, out);
  return out;
}

}  // namespace dancecut
