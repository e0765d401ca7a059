#include "dancecut/eval/take_agreement.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "dancecut/eval/annotators.h"
#include "dancecut/eval/truth.h"

namespace dancecut {

namespace {

bool scored_count(std::int64_t c, const take_agreement_options& o) {
  if (c < o.first_count || c > o.last_count) return false;
  return std::find(o.left_out.begin(), o.left_out.end(), c) == o.left_out.end();
}

}  // namespace

result<take_agreement> measure_take_agreement(std::span<const take_boundaries> takes,
                                              const take_agreement_options& o) {
  if (takes.size() < 2)
    return make_error(error_code::usage,
                      "agreement across takes needs at least 2 takes; got " + std::to_string(takes.size()));
  if (o.last_count < o.first_count || o.last_count < 0)
    return make_error(error_code::usage, "no counts to score: counts " + std::to_string(o.first_count) +
                                             ".." + std::to_string(o.last_count));
  const auto need = static_cast<std::size_t>(o.last_count) + 1;
  for (const take_boundaries& t : takes) {
    if ((!t.count_scores.empty() && t.count_scores.size() < need) ||
        (!t.count_cues.empty() && t.count_cues.size() < need))
      return make_error(error_code::range,
                        "take " + t.name + " carries cue values for " +
                            std::to_string(std::max(t.count_scores.size(), t.count_cues.size())) +
                            " counts; expected at least " + std::to_string(need) +
                            " (the scored counts end at " + std::to_string(o.last_count) + ")");
  }
  take_agreement out;
  out.options = o;
  const std::size_t n = takes.size();
  // Each take's boundaries in the scored counts, sorted and unique.
  // Each take's boundaries (all, for the neighbours of a disputed count) and those in the scored
  // counts, sorted and unique.
  std::vector<std::vector<std::int64_t>> all(n), marks(n);
  for (std::size_t i = 0; i < n; ++i) {
    out.takes.push_back(takes[i].name);
    all[i] = takes[i].counts;
    std::sort(all[i].begin(), all[i].end());
    all[i].erase(std::unique(all[i].begin(), all[i].end()), all[i].end());
    for (std::int64_t c : all[i])
      if (scored_count(c, o)) marks[i].push_back(c);
    out.boundaries.push_back(marks[i].size());
  }
  const auto has = [&](std::size_t i, std::int64_t c) {
    return std::binary_search(all[i].begin(), all[i].end(), c);
  };

  // The takes as annotators of the scored counts: exact-count pairwise F1 and Fleiss' kappa come
  // from the annotators' measure (one home for both).
  truth_file votes;
  votes.annotated = true;
  votes.source = "takes";
  votes.annotators = out.takes;
  for (std::int64_t c = std::max<std::int64_t>(o.first_count, 0); c <= o.last_count; ++c) {
    if (!scored_count(c, o)) continue;
    votes.row_counts.push_back(c);
    std::vector<std::uint8_t> row(n, 0);
    for (std::size_t i = 0; i < n; ++i) row[i] = has(i, c) ? 1 : 0;
    votes.votes.push_back(std::move(row));
  }
  out.counts = votes.row_counts.size();
  const annotator_agreement ag = measure_agreement(votes, o.first_count, o.last_count);
  out.fleiss_kappa = ag.fleiss_kappa;

  // Within one count: the same one-to-one matching as eval's +-1 count tolerance.
  std::vector<std::vector<double>> as_double(n);
  for (std::size_t i = 0; i < n; ++i) as_double[i].assign(marks[i].begin(), marks[i].end());
  double sum_exact = 0.0, sum_pm1 = 0.0;
  for (const pairwise_agreement& p : ag.pairs) {
    take_pair_score s;
    s.a = p.a;
    s.b = p.b;
    s.exact = make_detection_score(p.both, p.a_marks, p.b_marks);
    s.pm1 = score_detection(as_double[p.a], as_double[p.b], 1.0);
    s.f1_exact = p.f1;
    s.f1_pm1 = p.a_marks + p.b_marks == 0 ? 1.0 : s.pm1.f1;
    sum_exact += s.f1_exact;
    sum_pm1 += s.f1_pm1;
    out.pairs.push_back(s);
  }
  out.mean_f1_exact = sum_exact / static_cast<double>(out.pairs.size());
  out.mean_f1_pm1 = sum_pm1 / static_cast<double>(out.pairs.size());

  for (std::size_t r = 0; r < votes.row_counts.size(); ++r) {
    const std::int64_t c = votes.row_counts[r];
    std::size_t m = 0;
    for (std::uint8_t v : votes.votes[r]) m += v;
    if (m == n) out.agreed.push_back(c);
    if (m == 0 || m == n) continue;
    take_disagreement d;
    d.count = c;
    d.marked = m;
    const auto k = static_cast<std::size_t>(c);
    for (std::size_t i = 0; i < n; ++i) {
      take_at_count t;
      t.marked = votes.votes[r][i] != 0;
      t.neighbour = !t.marked && (has(i, c - 1) || has(i, c + 1));
      t.score =
          takes[i].count_scores.empty() ? std::numeric_limits<double>::quiet_NaN() : takes[i].count_scores[k];
      t.cues = takes[i].count_cues.empty() ? 0u : takes[i].count_cues[k];
      d.takes.push_back(t);
    }
    out.disagreements.push_back(std::move(d));
  }
  return out;
}

}  // namespace dancecut
