#include "dancecut/segment/segmentation.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <map>

#include "dancecut/core/format.h"
#include "dancecut/features/signal.h"
#include "segment/detail/select_max_sum.h"

namespace dancecut {

namespace {

constexpr std::array<method, 7> k_methods = {method::tempo,     method::symmetry,          method::landing,
                                             method::okada2015, method::shiratori,         method::shiratori_landing,
                                             method::dancecut};

// Adds cues to a count -> cues map.
void add(std::map<std::size_t, std::uint32_t>& m, std::span<const std::size_t> counts, std::uint32_t c) {
  for (std::size_t k : counts) m[k] |= c;
}

// Per count interval [count k, count k + 1): a descriptor of the movement (see docs/segmentation.md).
constexpr std::size_t k_dims = 20;
// Which descriptor dimensions describe the arms (and the whole body's effort), which the feet.
constexpr std::array<bool, k_dims> k_foot_dims = {false, false, false, false, false, false, false,
                                                  false, false, false, true,  true,  true,  false,
                                                  false, false, true,  true,  true,  true};

std::vector<std::array<double, k_dims>> count_descriptors(const feature_set& f, const count_grid& grid) {
  const std::size_t K = grid.size();
  std::vector<std::array<double, k_dims>> d(K > 0 ? K - 1 : 0);
  for (std::size_t k = 0; k + 1 < K; ++k) {
    auto& v = d[k];
    v.fill(std::nan(""));
    const auto b = static_cast<std::size_t>(std::max<std::int64_t>(grid.frame(k), static_cast<std::int64_t>(f.first_frame)));
    const auto e = static_cast<std::size_t>(std::max<std::int64_t>(grid.frame(k + 1), 0));
    if (e <= b) continue;
    std::array<double, k_dims> s{};
    for (std::size_t i = b; i < e; ++i) {
      for (int a = 0; a < 3; ++a) {
        s[static_cast<std::size_t>(a)] += f.left_wrist_body_leg[i][a];
        s[static_cast<std::size_t>(3 + a)] += f.right_wrist_body_leg[i][a];
      }
      s[6] += f.left_elbow_deg[i];
      s[7] += f.right_elbow_deg[i];
      s[8] += std::abs(f.left_elbow_deg[i] - f.right_elbow_deg[i]);
      s[9] += f.symmetric[i];
      s[10] += f.left_foot.contact[i];
      s[11] += f.right_foot.contact[i];
      s[13] += f.weight_effort_smooth_rad_per_s[i];
      s[16] += f.left_foot.height_leg[i];
      s[17] += f.right_foot.height_leg[i];
      s[18] += f.left_foot.speed_leg_per_s[i];
      s[19] += f.right_foot.speed_leg_per_s[i];
      if (i + 1 < f.num_frames) {
        s[14] += (f.left_wrist_body_leg[i + 1] - f.left_wrist_body_leg[i]).norm();
        s[15] += (f.right_wrist_body_leg[i + 1] - f.right_wrist_body_leg[i]).norm();
      }
    }
    const double inv = 1.0 / static_cast<double>(e - b);
    for (std::size_t j = 0; j < k_dims; ++j) v[j] = s[j] * inv;
    v[14] = s[14];
    v[15] = s[15];
    double landings = 0.0;
    for (const auto* ls : {&f.left_foot.landings, &f.right_foot.landings})
      for (std::size_t l : *ls)
        if (l >= b && l < e) landings += 1.0;
    v[12] = landings;
  }
  return d;
}

// Novelty per count: distance between the mean descriptors of the `w` count intervals before
// and after it, each dimension scaled by its robust spread over the dance.
std::vector<double> novelty_per_count(const std::vector<std::array<double, k_dims>>& d, std::size_t K, int w,
                                      bool feet) {
  std::vector<double> nov(K, 0.0);
  if (d.size() < 2) return nov;
  std::array<double, k_dims> scale{};
  for (std::size_t j = 0; j < k_dims; ++j) {
    // Standard deviation over the dance (not an inter-quartile range: a change that holds for
    // only a few counts must still register).
    double sum = 0.0, sum2 = 0.0;
    std::size_t cnt = 0;
    for (const auto& v : d)
      if (std::isfinite(v[j])) sum += v[j], sum2 += v[j] * v[j], ++cnt;
    const double mean = cnt ? sum / static_cast<double>(cnt) : 0.0;
    const double var = cnt ? sum2 / static_cast<double>(cnt) - mean * mean : 0.0;
    const double sd = var > 0.0 ? std::sqrt(var) : 0.0;
    scale[j] = sd > 1e-9 ? 1.0 / sd : 0.0;
  }
  const auto W = static_cast<std::size_t>(w);
  for (std::size_t k = 1; k < K; ++k) {
    const std::size_t before = std::min(W, k);
    const std::size_t after = std::min(W, d.size() - std::min(k, d.size()));
    if (after == 0) continue;
    double dist2 = 0.0;
    std::size_t used = 0;
    for (std::size_t j = 0; j < k_dims; ++j) {
      if (scale[j] == 0.0 || k_foot_dims[j] != feet) continue;
      double a = 0.0, b = 0.0;
      std::size_t na = 0, nb = 0;
      for (std::size_t i = k - before; i < k; ++i)
        if (std::isfinite(d[i][j])) a += d[i][j], ++na;
      for (std::size_t i = k; i < k + after; ++i)
        if (std::isfinite(d[i][j])) b += d[i][j], ++nb;
      if (na == 0 || nb == 0) continue;
      const double diff = (a / static_cast<double>(na) - b / static_cast<double>(nb)) * scale[j];
      dist2 += std::min(diff * diff, 16.0);  // one wild dimension cannot decide alone
      ++used;
    }
    nov[k] = used ? std::sqrt(dist2 / static_cast<double>(used)) : 0.0;
  }
  return nov;
}

// Robust z-score of per-count values over the counts after the first: (v - median) / (1.4826 MAD),
// the spread floored at 0.05 so a nearly constant dance does not blow tiny differences up.
std::vector<double> robust_z(const std::vector<double>& v) {
  std::vector<double> out(v.size(), 0.0);
  if (v.size() < 2) return out;
  const std::vector<double> inner(v.begin() + 1, v.end());
  const double med = percentile(inner, 50.0);
  std::vector<double> dev;
  for (double x : inner) dev.push_back(std::abs(x - med));
  const double mad = 1.4826 * percentile(dev, 50.0);
  const double spread = std::isfinite(mad) ? std::max(mad, 0.05) : 1.0;
  for (std::size_t k = 0; k < v.size(); ++k) out[k] = (v[k] - med) / spread;
  return out;
}

}  // namespace

status segment_options::validate() const {
  const segment_options& o = *this;
  auto bad = [](const char* what, double v, const char* expected) -> status {
    return make_error(error_code::value, std::string("segment option ") + what + " = " + format_number(v) +
                                             ": expected " + expected);
  };
  if (!(o.beta_beats >= 0.0 && o.beta_beats <= 0.5)) return bad("beta_beats", o.beta_beats, "0 to 0.5 beats");
  if (!(o.landing_merge_beats >= 0.0 && o.landing_merge_beats < 1.0))
    return bad("landing_merge_beats", o.landing_merge_beats, "0 to 1 beats");
  if (!(o.even_tolerance_beats >= 0.0 && o.even_tolerance_beats < 1.0))
    return bad("even_tolerance_beats", o.even_tolerance_beats, "0 to 1 beats");
  if (o.novelty_window_counts < 1 || o.novelty_window_counts > 16)
    return bad("novelty_window_counts", o.novelty_window_counts, "1 to 16 counts");
  if (o.min_gap_counts < 1 || o.min_gap_counts > 16)
    return bad("min_gap_counts", o.min_gap_counts, "1 to 16 counts");
  if (!std::isfinite(o.score_threshold)) return bad("score_threshold", o.score_threshold, "a finite score");
  if (auto s = check_body_cue_options(o); !s) return s;
  return ok_status();
}

segment_options every_cue_options() {
  segment_options o;
  o.footwork_weight = o.body_cue_weight;
  return o;
}

std::string_view method_name(method m) {
  switch (m) {
    case method::tempo: return "tempo";
    case method::symmetry: return "symmetry";
    case method::landing: return "landing";
    case method::okada2015: return "okada2015";
    case method::shiratori: return "shiratori";
    case method::shiratori_landing: return "shiratori+landing";
    case method::dancecut: return "dancecut";
  }
  return "?";
}

std::optional<method> method_from_name(std::string_view name) {
  for (method m : k_methods)
    if (method_name(m) == name) return m;
  if (name == "shiratori_landing") return method::shiratori_landing;
  return std::nullopt;
}

std::span<const method> all_methods() { return k_methods; }

std::vector<std::string_view> cue_names(std::uint32_t cues) {
  static constexpr std::array<std::string_view, 13> names = {
      "tempo", "symmetry", "landing",   "effort",   "novelty",   "rhythm",      "level",
      "turn",  "travel",   "isolation", "footwork", "arm_shape", "foot_pattern"};
  std::vector<std::string_view> out;
  for (std::size_t i = 0; i < names.size(); ++i)
    if (cues & (1u << i)) out.push_back(names[i]);
  return out;
}

std::vector<segment_span> segments_from_boundaries(std::span<const boundary> boundaries, const count_grid& grid) {
  std::vector<segment_span> out;
  if (grid.empty()) return out;
  const std::size_t last = grid.size() - 1;
  std::vector<std::pair<std::size_t, std::uint32_t>> starts;
  if (boundaries.empty() || boundaries.front().count != 0) starts.emplace_back(0, 0u);
  for (const boundary& b : boundaries)
    if (b.count < last) starts.emplace_back(b.count, b.cues);
  for (std::size_t i = 0; i < starts.size(); ++i) {
    segment_span s;
    s.start_count = starts[i].first;
    s.end_count = i + 1 < starts.size() ? starts[i + 1].first : last;
    s.start_frame = grid.frame(s.start_count);
    s.end_frame = grid.frame(s.end_count);
    s.start_s = grid.time_s(s.start_count);
    s.end_s = grid.time_s(s.end_count);
    s.cues = starts[i].second;
    out.push_back(s);
  }
  return out;
}

namespace {

// Fails when the grid cannot carry a segmentation of these features.
status check_grid(const feature_set& f, const count_grid& grid) {
  if (grid.size() < 2)
    return make_error(error_code::usage,
                      "the count grid has " + std::to_string(grid.size()) +
                          " count(s) inside the take; expected at least 2 (is count 0, --start, at or after the "
                          "take's end, or the take shorter than a beat?)");
  if (grid.num_frames() != f.num_frames || std::abs(grid.frame_time_s() - f.frame_time_s) > 1e-12)
    return make_error(error_code::usage, "the count grid (" + std::to_string(grid.num_frames()) + " frames of " +
                                             format_number(grid.frame_time_s()) +
                                             " s) was not built for these features (" + std::to_string(f.num_frames) +
                                             " frames of " + format_number(f.frame_time_s) + " s)");
  return ok_status();
}

// The rules' events on counts, shared by every method.
struct rule_events {
  std::vector<std::size_t> phrase;          // rule 1: phrase starts
  std::vector<std::size_t> even;            // rule 3: counts of even-rhythm landings
  std::vector<std::size_t> landing_counts;  // every landing's count, sorted, unique
  std::vector<std::size_t> effort;          // Weight Effort minima moved to the nearest count
};

// Fills out.symmetry_candidates and out.landings and returns the other events.
rule_events find_rule_events(const feature_set& f, const count_grid& grid, const segment_options& o,
                             segmentation& out) {
  rule_events ev;
  ev.phrase = phrase_start_counts(grid);
  out.symmetry_candidates = snap_frames_to_counts(f.symmetry_switches, grid, o.beta_beats);
  out.landings = rhythm_landings(f.left_foot.landings, f.right_foot.landings, grid, o.beta_beats,
                                 o.landing_merge_beats, o.even_tolerance_beats);
  ev.even = even_rhythm_counts(out.landings);
  for (const landing& l : out.landings)
    if (l.count >= 0) ev.landing_counts.push_back(static_cast<std::size_t>(l.count));
  std::sort(ev.landing_counts.begin(), ev.landing_counts.end());
  ev.landing_counts.erase(std::unique(ev.landing_counts.begin(), ev.landing_counts.end()),
                          ev.landing_counts.end());
  ev.effort = nearest_counts(f.effort_minima, grid);
  return ev;
}

// Adds `counts` to the removed list when they are even-rhythm counts (rule 3's removals).
void note_even_removals(std::span<const std::size_t> counts, const rule_events& ev, segmentation& out) {
  for (std::size_t k : counts)
    if (std::binary_search(ev.even.begin(), ev.even.end(), k)) out.removed_counts.push_back(k);
}

// The fixed-rule methods (every method but dancecut): their cues per count.
void apply_fixed_rules(method which, const rule_events& ev, segmentation& out,
                       std::map<std::size_t, std::uint32_t>& cues) {
  switch (which) {
    case method::tempo:
      add(cues, ev.phrase, cue_tempo);
      break;
    case method::symmetry:
      add(cues, ev.phrase, cue_tempo);
      add(cues, out.symmetry_candidates, cue_symmetry);
      break;
    case method::landing:
      add(cues, ev.phrase, cue_tempo);
      add(cues, ev.landing_counts, cue_landing);
      break;
    case method::okada2015:
      add(cues, ev.phrase, cue_tempo);
      note_even_removals(out.symmetry_candidates, ev, out);
      add(cues, remove_counts(out.symmetry_candidates, ev.even), cue_symmetry);
      break;
    case method::shiratori:
      add(cues, ev.effort, cue_effort);
      break;
    case method::shiratori_landing:
      note_even_removals(ev.effort, ev, out);
      add(cues, remove_counts(ev.effort, ev.even), cue_effort);
      break;
    case method::dancecut:
      break;
  }
}

// Per-count flags of the rule events, for the dancecut score.
struct count_flags {
  std::vector<std::uint8_t> sym, even, rhythm, effort;
};

count_flags flag_counts(std::size_t K, const rule_events& ev, const segmentation& out) {
  count_flags fl{std::vector<std::uint8_t>(K, 0), std::vector<std::uint8_t>(K, 0),
                 std::vector<std::uint8_t>(K, 0), std::vector<std::uint8_t>(K, 0)};
  for (std::size_t k : out.symmetry_candidates) fl.sym[k] = 1;
  for (std::size_t k : ev.even) fl.even[k] = 1;
  for (std::size_t k : ev.effort) fl.effort[k] = 1;
  for (std::size_t i = 1; i + 1 < out.landings.size(); ++i)
    if (out.landings[i].count >= 0 && !out.landings[i].even)
      fl.rhythm[static_cast<std::size_t>(out.landings[i].count)] = 1;
  return fl;
}

// dancecut: the score and the cues seen at every count (out.count_scores, out.count_cues, out.body).
void score_counts(const feature_set& f, const count_grid& grid, const segment_options& o,
                  const count_flags& fl, segmentation& out) {
  const std::size_t K = grid.size();
  const auto desc = count_descriptors(f, grid);
  // Robust z-scores of the arm and the foot novelty over the counts.
  const std::vector<double> arm_z = robust_z(novelty_per_count(desc, K, o.novelty_window_counts, false));
  const std::vector<double> foot_z = robust_z(novelty_per_count(desc, K, o.novelty_window_counts, true));
  out.body = compute_body_cues(f, grid, o);
  out.count_scores.assign(K, 0.0);
  out.count_cues.assign(K, 0);
  for (std::size_t k = 0; k < K; ++k) {
    const double za = o.novelty_weight * std::max(0.0, arm_z[k]);
    const double zf = o.foot_novelty_weight * std::max(0.0, foot_z[k]);
    double s = za + zf;
    std::uint32_t c = 0;
    if (za >= 0.5 * o.score_threshold) c |= cue_novelty;
    if (zf >= 0.5 * o.score_threshold) c |= cue_rhythm;
    if (fl.sym[k] && !fl.even[k]) s += o.symmetry_weight, c |= cue_symmetry;
    if (fl.rhythm[k]) s += o.rhythm_weight, c |= cue_rhythm;
    if (fl.effort[k]) s += o.effort_weight, c |= cue_effort;
    // A leading-foot switch keeps the landing interval but breaks the alternation: the even rhythm
    // there is no sign of "inside a unit".
    if (fl.even[k] && !(o.lead_switch_cancels_even && out.body.lead_switch[k])) s -= o.even_penalty;
    if (grid.count_in_phrase(k) % 2 == 1) s -= o.odd_count_penalty;
    s += out.body.score[k];
    c |= body_cue_bits(out.body, k);
    out.count_scores[k] = s;
    out.count_cues[k] = c;
  }
}

// dancecut: rule 1 first, then candidates by decreasing score, each kept only when no kept
// boundary lies closer than min_gap_counts.
void pick_boundaries(const segment_options& o, const rule_events& ev, const count_flags& fl,
                     segmentation& out, std::map<std::size_t, std::uint32_t>& cues) {
  const std::size_t K = out.count_scores.size();
  std::vector<std::uint8_t> taken(K, 0);
  const auto gap = static_cast<std::size_t>(o.min_gap_counts);
  auto free_at = [&](std::size_t k) {
    for (std::size_t j = (k >= gap - 1 ? k - (gap - 1) : 0); j <= std::min(K - 1, k + gap - 1); ++j)
      if (taken[j] && j != k) return false;
    return true;
  };
  for (std::size_t k : ev.phrase) {
    taken[k] = 1;
    cues[k] |= cue_tempo | out.count_cues[k];
  }
  std::vector<std::size_t> order;
  for (std::size_t k = 0; k < K; ++k)
    if (!taken[k] && out.count_scores[k] >= o.score_threshold) order.push_back(k);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return out.count_scores[a] > out.count_scores[b]; });
  if (o.select_by_sum) {
    // The set with the largest sum of (score - threshold), every two kept counts at least `gap`
    // apart and `gap` from every phrase start (taken already; detail::select_max_sum).
    const std::vector<std::uint8_t> chosen =
        detail::select_max_sum(out.count_scores, ev.phrase, gap, o.score_threshold);
    std::vector<std::size_t> kept;
    for (std::size_t k : order)
      if (chosen[k]) kept.push_back(k);
    for (std::size_t k : order)
      if (!chosen[k]) kept.push_back(k);  // not chosen: taken only where still free (a gain of 0)
    order = std::move(kept);
  }
  for (std::size_t k : order) {
    if (!free_at(k)) {
      if (fl.sym[k]) out.removed_counts.push_back(k);
      continue;
    }
    taken[k] = 1;
    cues[k] |= out.count_cues[k] ? out.count_cues[k] : cue_novelty;
  }
  for (std::size_t k : out.symmetry_candidates)
    if (fl.even[k]) out.removed_counts.push_back(k);
  std::sort(out.removed_counts.begin(), out.removed_counts.end());
  out.removed_counts.erase(std::unique(out.removed_counts.begin(), out.removed_counts.end()),
                           out.removed_counts.end());
}

// The boundaries (sorted by count) and the segments between them.
void emit_boundaries(const std::map<std::size_t, std::uint32_t>& cues, const count_grid& grid,
                     const segment_options& o, segmentation& out) {
  for (const auto& [k, c] : cues) {
    boundary b;
    b.count = k;
    b.frame = grid.frame(k);
    b.time_s = grid.time_s(k);
    b.cues = c;
    b.score = o.which == method::dancecut ? (grid.is_phrase_start(k) ? std::max(out.count_scores[k], o.score_threshold)
                                                                     : out.count_scores[k])
                                          : static_cast<double>(std::popcount(c));
    out.boundaries.push_back(b);
  }
  out.segments = segments_from_boundaries(out.boundaries, grid);
}

}  // namespace

namespace detail {

// best[k] is the best sum over counts < k, choosing count k - 1 or not. The phrase starts are left
// out of the programme, not forced into it with a large gain: phrase starts closer than the gap (a
// phrase shift of the estimated grid, 4-count phrases) made a forced one crowd out its choices.
std::vector<std::uint8_t> select_max_sum(std::span<const double> scores,
                                         std::span<const std::size_t> phrase_starts, std::size_t gap,
                                         double threshold) {
  const std::size_t K = scores.size();
  if (K == 0) return {};
  gap = std::max<std::size_t>(gap, 1);
  std::vector<double> gain(K, -1.0);
  for (std::size_t k = 0; k < K; ++k)
    if (scores[k] >= threshold) gain[k] = scores[k] - threshold;
  for (std::size_t p : phrase_starts)
    for (std::size_t j = p >= gap - 1 ? p - (gap - 1) : 0; j <= std::min(K - 1, p + gap - 1); ++j)
      gain[j] = -1.0;
  std::vector<double> best(K + 1, 0.0);
  std::vector<std::uint8_t> pick(K + 1, 0);
  for (std::size_t k = 1; k <= K; ++k) {
    best[k] = best[k - 1];
    const double g = gain[k - 1];
    if (g < 0.0) continue;
    const double with = g + best[k > gap ? k - gap : 0];
    if (with > best[k]) best[k] = with, pick[k] = 1;
  }
  std::vector<std::uint8_t> chosen(K, 0);
  for (std::size_t k = K; k > 0;) {
    if (pick[k]) {
      chosen[k - 1] = 1;
      k = k > gap ? k - gap : 0;
    } else {
      --k;
    }
  }
  return chosen;
}

}  // namespace detail

result<segmentation> segment(const feature_set& f, const count_grid& grid, const segment_options& o) {
  if (auto s = o.validate(); !s) return s.error();
  if (auto s = check_grid(f, grid); !s) return s.error();
  segmentation out;
  out.which = o.which;
  out.options = o;
  const rule_events ev = find_rule_events(f, grid, o, out);
  std::map<std::size_t, std::uint32_t> cues;
  if (o.which == method::dancecut) {
    const count_flags fl = flag_counts(grid.size(), ev, out);
    score_counts(f, grid, o, fl, out);
    pick_boundaries(o, ev, fl, out, cues);
  } else {
    apply_fixed_rules(o.which, ev, out, cues);
  }
  emit_boundaries(cues, grid, o, out);
  return out;
}

}  // namespace dancecut
