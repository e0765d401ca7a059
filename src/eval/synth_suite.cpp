#include "dancecut/eval/synth_suite.h"

#include "dancecut/eval/evaluate.h"
#include "dancecut/features/feature_set.h"
#include "dancecut/segment/count_grid.h"

namespace dancecut {

synth_options suite_dance_options(const synth_suite& suite, std::uint64_t seed) {
  synth_options o;
  o.bpm = 95.0 + static_cast<double>((seed * 37) % 56);
  constexpr double fps[] = {30.0, 40.0, 60.0};
  o.fps = fps[seed % 3];
  o.start_s = 1.5;
  o.choreography.num_phrases = suite.num_phrases;
  o.choreography.seed = seed;
  o.choreography.family = suite.family;
  o.jitter_deg = suite.jitter_deg;
  o.wobble_beats = suite.wobble_beats;
  o.behind_beat_s = suite.behind_beat_s;
  return o;
}

result<suite_score> score_synth_suite(const synth_suite& suite, const segment_options& options) {
  suite_score out;
  std::size_t hits = 0, hits1 = 0, nref = 0, nest = 0;
  for (std::uint64_t seed : suite.seeds) {
    const synth_options so = suite_dance_options(suite, seed);
    result<synth_dance> d = synthesize_dance(so);
    if (!d) return std::move(d).take_error();
    result<feature_set> f = extract_features(d->dance);
    if (!f) return std::move(f).take_error();
    result<count_grid> g =
        count_grid::from_tempo(so.bpm, so.start_s, d->dance.frame_time_s, d->dance.num_frames);
    if (!g) return std::move(g).take_error();
    result<segmentation> s = segment(*f, *g, options);
    if (!s) return std::move(s).take_error();
    std::vector<boundary_point> truth, pred;
    std::vector<labelled_boundary> labelled;
    std::vector<std::int64_t> pred_counts;
    for (std::size_t i = 0; i < d->boundary_counts.size(); ++i) {
      truth.push_back({d->boundary_counts[i], d->boundary_times_s[i]});
      if (i > 0 && i < d->plan.units.size())
        labelled.push_back({d->boundary_counts[i], change_names(d->plan.units[i].changes)});
    }
    for (const boundary& b : s->boundaries) {
      pred.push_back({static_cast<std::int64_t>(b.count), b.time_s});
      pred_counts.push_back(static_cast<std::int64_t>(b.count));
    }
    const auto last = static_cast<std::int64_t>(g->size()) - 1;
    const boundary_evaluation e = evaluate_boundaries(truth, pred, 0, last);
    hits += e.results[0].score.hits;
    hits1 += e.results[1].score.hits;
    nref += e.results[0].score.num_reference;
    nest += e.results[0].score.num_estimated;
    const std::vector<kind_recall> k = recall_by_kind(labelled, pred_counts);
    accumulate(out.by_kind, k);
    for (const labelled_boundary& b : labelled) {
      if (b.count % 8 == 0) continue;
      bool hit = false;
      for (std::int64_t p : pred_counts) hit = hit || p == b.count;
      if (!hit)
        out.misses.push_back("seed " + std::to_string(seed) + " count " + std::to_string(b.count) + " (" +
                             b.changes + ")");
    }
    for (std::int64_t x : e.extra)
      out.extras.push_back("seed " + std::to_string(seed) + " count " + std::to_string(x));
  }
  out.exact = make_detection_score(hits, nref, nest);
  out.pm1 = make_detection_score(hits1, nref, nest);
  return out;
}

}  // namespace dancecut
