#include "dancecut/segment/body_cues.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <limits>
#include <numbers>
#include <span>
#include <string>
#include <utility>

#include "dancecut/features/foot_contact.h"
#include "dancecut/features/pose_trajectory.h"
#include "dancecut/features/signal.h"
#include "dancecut/segment/segmentation.h"

namespace dancecut {

namespace {

constexpr double k_nan = std::numeric_limits<double>::quiet_NaN();

struct interval {
  std::size_t b = 0, e = 0;  // frames [b, e)
};

double mean_of(const std::vector<double>& x, interval r) {
  double s = 0.0;
  std::size_t n = 0;
  for (std::size_t i = r.b; i < r.e; ++i)
    if (std::isfinite(x[i])) s += x[i], ++n;
  return n ? s / static_cast<double>(n) : k_nan;
}

double range_of(const std::vector<double>& x, interval r) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (std::size_t i = r.b; i < r.e; ++i)
    if (std::isfinite(x[i])) lo = std::min(lo, x[i]), hi = std::max(hi, x[i]);
  return hi >= lo ? hi - lo : k_nan;
}

double max_of(const std::vector<double>& x, interval r) {
  double hi = -std::numeric_limits<double>::infinity();
  for (std::size_t i = r.b; i < r.e; ++i)
    if (std::isfinite(x[i])) hi = std::max(hi, x[i]);
  return std::isfinite(hi) ? hi : k_nan;
}

double last_finite(const std::vector<double>& x, interval r, bool from_end) {
  if (r.e <= r.b) return k_nan;
  for (std::size_t j = 0; j < r.e - r.b; ++j) {
    const double v = x[from_end ? r.e - 1 - j : r.b + j];
    if (std::isfinite(v)) return v;
  }
  return k_nan;
}

// Mean of v over the intervals [from, to) that are finite.
double window_mean(const std::vector<double>& v, std::size_t from, std::size_t to) {
  double s = 0.0;
  std::size_t n = 0;
  for (std::size_t i = from; i < to && i < v.size(); ++i)
    if (std::isfinite(v[i])) s += v[i], ++n;
  return n ? s / static_cast<double>(n) : k_nan;
}

// The pose trajectories' changes (features/pose_trajectory.h) and their ratios to the step, or to
// the cue's texture factor times the given percentile of the dance's changes when that is larger
// (pose_texture_* for the arm shape, from arm_shape_texture_onset_leg, and the foot pattern,
// arm_motion_texture_factor, and
// foot_lift_texture_*).
void add_pose_changes(const feature_set& fs, const count_grid& grid, const segment_options& o,
                      body_cue_values& c) {
  pose_trajectory_options po;
  po.window_counts = o.pose_window_counts;
  po.samples_per_count = o.pose_samples_per_count;
  po.foot_phase_offset_counts = o.foot_phase_offset_counts;
  pose_trajectory_changes p = pose_trajectory_change(fs, grid, po);
  // onset: the percentile must reach it for the texture to apply (0: always).
  const auto ratios = [&](const std::vector<double>& leg, double step, std::vector<double>& ratio,
                          double factor, double pct, double onset = 0.0) {
    double used = step;
    if (factor > 0.0 && leg.size() > 2) {
      const std::span<const double> inner(leg.begin() + 1, leg.end() - 1);
      const double q = percentile(inner, pct);
      if (q >= onset) used = std::max(step, factor * q);
    }
    ratio.resize(leg.size());
    for (std::size_t k = 0; k < leg.size(); ++k) ratio[k] = leg[k] / used;
    return used;
  };
  const double f = o.pose_texture_factor, pct = o.pose_texture_percentile;
  c.arm_shape_step_used_leg = ratios(p.arm_change_leg, o.arm_shape_step_leg, c.arm_shape_change, f, pct,
                                     o.arm_shape_texture_onset_leg);
  c.foot_pattern_step_used_leg =
      ratios(p.foot_change_leg, o.foot_pattern_step_leg, c.foot_pattern_change, f, pct);
  c.arm_motion_step_used_leg = ratios(p.arm_motion_change_leg, o.arm_motion_step_leg_per_count,
                                      c.arm_motion_change, o.arm_motion_texture_factor, pct);
  c.foot_lift_step_used_leg = ratios(p.foot_lift_change_leg, o.foot_lift_step_leg, c.foot_lift_change,
                                     o.foot_lift_texture_factor, o.foot_lift_texture_percentile);
  c.arm_shape_leg = std::move(p.arm_change_leg);
  c.foot_pattern_leg = std::move(p.foot_change_leg);
  c.foot_lift_leg = std::move(p.foot_lift_change_leg);
  c.arm_motion_leg = std::move(p.arm_motion_change_leg);
}

// The arm figure's and the foot pattern's ratios at count k: the larger of the two measures of
// each kind (0 past a measure's end).
double ratio_at(const std::vector<double>& v, std::size_t k) { return k < v.size() ? v[k] : 0.0; }
double arm_ratio(const body_cue_values& c, std::size_t k) {
  return std::max(ratio_at(c.arm_shape_change, k), ratio_at(c.arm_motion_change, k));
}
double foot_ratio(const body_cue_values& c, std::size_t k) {
  return std::max(ratio_at(c.foot_pattern_change, k), ratio_at(c.foot_lift_change, k));
}

// Each foot's landings (fractional counts) from the landing detector run again on the features'
// toe signals with the landing pattern's own thresholds (segment_options::landing_pattern_*).
std::array<std::vector<double>, 2> steady_landings(const feature_set& f, const count_grid& grid,
                                                   const segment_options& o) {
  contact_thresholds th;
  th.landing_speed_leg_per_s = o.landing_pattern_speed_leg_per_s;
  th.landing_max_height_leg = o.landing_pattern_height_leg;
  th.takeoff_accel_leg_per_s2 = o.landing_pattern_takeoff_accel_leg_per_s2;
  th.touchdown_height_leg = o.landing_pattern_touchdown_height_leg;
  std::array<std::vector<double>, 2> at;
  if (grid.size() < 2) return at;
  const std::size_t b = f.first_frame;
  for (int foot = 0; foot < 2; ++foot) {
    const foot_signals& ft = foot == 0 ? f.left_foot : f.right_foot;
    if (ft.speed_leg_per_s.size() != f.num_frames || f.num_frames <= b) continue;
    const std::size_t n = f.num_frames - b;
    std::vector<std::uint8_t> contact(n);
    const contact_events ev = detect_contacts(std::span(ft.speed_leg_per_s).subspan(b, n),
                                              std::span(ft.accel_leg_per_s2).subspan(b, n),
                                              std::span(ft.height_leg).subspan(b, n), th, contact);
    for (std::size_t l : ev.landings) {
      at[static_cast<std::size_t>(foot)].push_back(grid.count_at(static_cast<double>(l + b) * f.frame_time_s));
    }
  }
  return at;
}

// The landings (both feet) in [from, from + 2) counts, as phases from `from`, each foot sorted.
using foot_phases = std::array<std::vector<double>, 2>;
foot_phases window_phases(const std::array<std::vector<double>, 2>& at, double from) {
  foot_phases w;
  for (std::size_t foot = 0; foot < 2; ++foot)
    for (double x : at[foot])
      if (x >= from && x < from + 2.0) w[foot].push_back(x - from);
  return w;
}

// Landings of two windows left unmatched: per foot, a one-to-one matching within `tol` counts
// (one sweep over both sorted lists, as eval/boundary_match.h), the feet of `b` swapped if asked.
double unmatched_landings(const foot_phases& a, const foot_phases& b, double tol, bool swap_b) {
  double left = 0.0;
  for (std::size_t foot = 0; foot < 2; ++foot) {
    const std::vector<double>& x = a[foot];
    const std::vector<double>& y = b[swap_b ? 1 - foot : foot];
    std::size_t i = 0, j = 0, pairs = 0;
    while (i < x.size() && j < y.size()) {
      if (std::abs(x[i] - y[j]) <= tol)
        ++pairs, ++i, ++j;
      else if (x[i] < y[j])
        ++i;
      else
        ++j;
    }
    left += static_cast<double>(x.size() + y.size() - 2 * pairs);
  }
  return left;
}

// The landing pattern's change at every count (body_cues.h): the 2 counts after k (from a
// quarter count before it, so a landing on the count a little early stays in its window) against
// the 2 before. Steps on every other count land with one foot in each 2-count window, the other
// foot in the next: where both windows hold the landings of one foot, each a different one, the
// rhythm goes on when the counts after mirror (feet swapped) the counts before.
// Only the even counts of a phrase: a window from an odd count straddles two 2-count figures.
void add_landing_pattern(const feature_set& f, const count_grid& grid, const segment_options& o,
                         body_cue_values& c) {
  const std::size_t K = grid.size();
  c.landing_pattern_landings.assign(K, 0.0);
  c.landing_pattern_change.assign(K, 0.0);
  const auto at = steady_landings(f, grid, o);
  const double tol = o.landing_pattern_tolerance_counts;
  const auto one_foot = [](const foot_phases& w) -> int {
    if (w[0].empty() == w[1].empty()) return -1;
    return w[0].empty() ? 1 : 0;
  };
  for (std::size_t k = 2; k + 2 < K; ++k) {
    if (grid.count_in_phrase(k) % 2 == 1) continue;
    const double x = static_cast<double>(k) - 0.25;
    const foot_phases after = window_phases(at, x), before = window_phases(at, x - 2.0);
    double d = unmatched_landings(after, before, tol, false);
    const int fa = one_foot(after), fb = one_foot(before);
    if (fa >= 0 && fb >= 0 && fa != fb) d = std::min(d, unmatched_landings(after, before, tol, true));
    c.landing_pattern_landings[k] = d;
  }
  // A dance whose landings change on most even counts (the Perfume dancers': median 1-2 landings,
  // the synthetic dancer's 0): the step becomes the texture factor times that median when larger.
  std::vector<double> even;
  for (std::size_t k = 2; k + 2 < K; ++k)
    if (grid.count_in_phrase(k) % 2 == 0 && !grid.is_phrase_start(k))
      even.push_back(c.landing_pattern_landings[k]);
  double step = o.landing_pattern_step_landings;
  if (o.landing_pattern_texture_factor > 0.0 && !even.empty())
    step = std::max(
        step, o.landing_pattern_texture_factor * percentile(even, o.landing_pattern_texture_percentile));
  c.landing_pattern_step_used = step;
  for (std::size_t k = 0; k < K; ++k) c.landing_pattern_change[k] = c.landing_pattern_landings[k] / step;
}

}  // namespace

std::uint32_t body_cue_bits(const body_cue_values& c, std::size_t k) {
  if (k >= c.score.size()) return 0;
  std::uint32_t bits = 0;
  if (c.level_change[k] >= 1.0) bits |= cue_level;
  if (c.turn_change[k] >= 1.0) bits |= cue_turn;
  if (c.travel_change[k] >= 1.0) bits |= cue_travel;
  if (c.isolation_change[k] >= 1.0) bits |= cue_isolation;
  if (c.footwork_change[k] >= 1.0 || c.lead_switch[k]) bits |= cue_footwork;
  if (arm_ratio(c, k) >= 1.0) bits |= cue_arm_shape;
  if (foot_ratio(c, k) >= 1.0 || ratio_at(c.landing_pattern_change, k) >= 1.0) bits |= cue_foot_pattern;
  return bits;
}

status check_body_cue_options(const segment_options& o) {
  const auto bad = [](const char* what, double v, const char* expected) -> status {
    return make_error(error_code::value, std::string("segment option ") + what + " = " + std::to_string(v) +
                                             ": expected " + expected);
  };
  if (o.body_window_counts < 1 || o.body_window_counts > 16)
    return bad("body_window_counts", o.body_window_counts, "1 to 16 counts");
  if (o.pose_window_counts < 1 || o.pose_window_counts > 16)
    return bad("pose_window_counts", o.pose_window_counts, "1 to 16 counts");
  if (o.pose_samples_per_count < 1 || o.pose_samples_per_count > 32)
    return bad("pose_samples_per_count", o.pose_samples_per_count, "1 to 32 samples a count");
  if (!(o.foot_phase_offset_counts >= -1.0 && o.foot_phase_offset_counts <= 1.0))
    return bad("foot_phase_offset_counts", o.foot_phase_offset_counts, "-1 to 1 counts");
  const std::pair<const char*, double> steps[] = {
      {"level_step_leg", o.level_step_leg},
      {"turn_step_deg", o.turn_step_deg},
      {"travel_step_body_per_count", o.travel_step_body_per_count},
      {"sway_step_leg", o.sway_step_leg},
      {"twist_step_deg", o.twist_step_deg},
      {"tilt_step_deg", o.tilt_step_deg},
      {"kick_step_leg", o.kick_step_leg},
      {"foot_rhythm_step_leg_per_s", o.foot_rhythm_step_leg_per_s},
      {"arm_shape_step_leg", o.arm_shape_step_leg},
      {"foot_pattern_step_leg", o.foot_pattern_step_leg},
      {"foot_lift_step_leg", o.foot_lift_step_leg},
      {"arm_motion_step_leg_per_count", o.arm_motion_step_leg_per_count}};
  for (const auto& [name, v] : steps)
    if (!(v > 0.0) || !std::isfinite(v)) return bad(name, v, "a step > 0 in its unit");
  if (!(o.body_dead_zone >= 0.0 && o.body_dead_zone < 1.0))
    return bad("body_dead_zone", o.body_dead_zone, "0 to 1 (exclusive)");
  if (!(o.pose_texture_percentile >= 0.0 && o.pose_texture_percentile <= 100.0))
    return bad("pose_texture_percentile", o.pose_texture_percentile, "0 to 100 (percent of the counts)");
  if (!(o.lead_switch_max_counts > 0.0 && o.lead_switch_max_counts <= 8.0))
    return bad("lead_switch_max_counts", o.lead_switch_max_counts, "over 0 up to 8 counts");
  if (!(o.lead_switch_short_counts > 0.0 && o.lead_switch_short_counts <= o.lead_switch_max_counts))
    return bad("lead_switch_short_counts", o.lead_switch_short_counts, "over 0 up to lead_switch_max_counts");
  if (!(o.lead_switch_interval_tolerance_counts >= 0.0 && o.lead_switch_interval_tolerance_counts <= 1.0))
    return bad("lead_switch_interval_tolerance_counts", o.lead_switch_interval_tolerance_counts,
               "0 to 1 counts");
  if (!(o.body_persistence >= 0.0 && o.body_persistence <= 1.0))
    return bad("body_persistence", o.body_persistence, "0 to 1");
  if (!(o.footwork_weight >= 0.0) || !std::isfinite(o.footwork_weight))
    return bad("footwork_weight", o.footwork_weight, ">= 0");
  if (!(o.body_cue_weight >= 0.0) || !std::isfinite(o.body_cue_weight))
    return bad("body_cue_weight", o.body_cue_weight, ">= 0");
  if (!(o.body_cue_cap >= 0.0) || !std::isfinite(o.body_cue_cap))
    return bad("body_cue_cap", o.body_cue_cap, ">= 0");
  if (!(o.body_texture_factor >= 0.0 && o.body_texture_factor <= 100.0))
    return bad("body_texture_factor", o.body_texture_factor, "0 (off) to 100 times the median change");
  if (!std::isfinite(o.lead_switch_weight))
    return bad("lead_switch_weight", o.lead_switch_weight, "a finite score");
  if (!(o.arm_shape_weight >= 0.0) || !std::isfinite(o.arm_shape_weight))
    return bad("arm_shape_weight", o.arm_shape_weight, ">= 0");
  if (!(o.foot_pattern_weight >= 0.0) || !std::isfinite(o.foot_pattern_weight))
    return bad("foot_pattern_weight", o.foot_pattern_weight, ">= 0");
  if (!(o.arm_motion_texture_factor >= 0.0 && o.arm_motion_texture_factor <= 100.0))
    return bad("arm_motion_texture_factor", o.arm_motion_texture_factor,
               "0 (off) to 100 times the percentile");
  if (!(o.foot_lift_texture_factor >= 0.0 && o.foot_lift_texture_factor <= 100.0))
    return bad("foot_lift_texture_factor", o.foot_lift_texture_factor, "0 (off) to 100 times the percentile");
  if (!(o.foot_lift_texture_percentile >= 0.0 && o.foot_lift_texture_percentile <= 100.0))
    return bad("foot_lift_texture_percentile", o.foot_lift_texture_percentile,
               "0 to 100 (percent of the counts)");
  if (!(o.arm_shape_texture_onset_leg >= 0.0 && o.arm_shape_texture_onset_leg <= 10.0))
    return bad("arm_shape_texture_onset_leg", o.arm_shape_texture_onset_leg, "0 (always) to 10 leg lengths");
  if (!(o.body_texture_held_min >= 0.0 && o.body_texture_held_min < 1.0))
    return bad("body_texture_held_min", o.body_texture_held_min, "0 (off) to 1 (exclusive) steps");
  if (!(o.landing_pattern_weight >= 0.0) || !std::isfinite(o.landing_pattern_weight))
    return bad("landing_pattern_weight", o.landing_pattern_weight, ">= 0");
  const std::pair<const char*, double> landing[] = {
      {"landing_pattern_step_landings", o.landing_pattern_step_landings},
      {"landing_pattern_speed_leg_per_s", o.landing_pattern_speed_leg_per_s},
      {"landing_pattern_height_leg", o.landing_pattern_height_leg},
      {"landing_pattern_takeoff_accel_leg_per_s2", o.landing_pattern_takeoff_accel_leg_per_s2},
      {"landing_pattern_touchdown_height_leg", o.landing_pattern_touchdown_height_leg}};
  for (const auto& [name, v] : landing)
    if (!(v > 0.0) || !std::isfinite(v)) return bad(name, v, "> 0 in its unit");
  if (!(o.landing_pattern_texture_factor >= 0.0 && o.landing_pattern_texture_factor <= 100.0))
    return bad("landing_pattern_texture_factor", o.landing_pattern_texture_factor,
               "0 (off) to 100 times the median");
  if (!(o.landing_pattern_texture_percentile >= 0.0 && o.landing_pattern_texture_percentile <= 100.0))
    return bad("landing_pattern_texture_percentile", o.landing_pattern_texture_percentile,
               "0 to 100 (percent of the even counts)");
  if (!(o.landing_pattern_tolerance_counts >= 0.0 && o.landing_pattern_tolerance_counts <= 1.0))
    return bad("landing_pattern_tolerance_counts", o.landing_pattern_tolerance_counts, "0 to 1 counts");
  if (!(o.pose_texture_factor >= 0.0 && o.pose_texture_factor <= 100.0))
    return bad("pose_texture_factor", o.pose_texture_factor, "0 (off) to 100 times the median change");
  return ok_status();
}

body_cue_values compute_body_cues(const feature_set& f, const count_grid& grid, const segment_options& o) {
  body_cue_values c;
  const std::size_t K = grid.size();
  if (K < 2) return c;
  const std::size_t I = K - 1;
  for (auto* v : {&c.level_leg, &c.heading_deg, &c.travel_a_body, &c.travel_b_body, &c.sway_leg, &c.twist_deg,
                  &c.tilt_deg, &c.kick_leg, &c.step_beat_leg_per_s, &c.step_phase_deg})
    v->assign(I, k_nan);
  for (auto* v :
       {&c.level_change, &c.turn_change, &c.travel_change, &c.isolation_change, &c.footwork_change,
        &c.arm_shape_leg, &c.foot_pattern_leg, &c.foot_lift_leg, &c.arm_motion_leg, &c.arm_shape_change,
        &c.foot_pattern_change, &c.foot_lift_change, &c.arm_motion_change, &c.score})
    v->assign(K, 0.0);
  c.lead_switch.assign(K, 0);
  const body_signals& s = f.body_motion;
  if (s.hip_height_leg.size() != f.num_frames) return c;

  // All landings of both feet, as (time in counts, foot); a landing of both feet within the
  // merge tolerance is one landing of foot 2.
  struct hit {
    double at;  // fractional count
    int foot;
  };
  std::vector<hit> hits;
  const auto frac_count = [&](std::size_t frame) { return grid.count_at(static_cast<double>(frame) * f.frame_time_s); };
  for (int foot = 0; foot < 2; ++foot)
    for (std::size_t l : (foot == 0 ? f.left_foot.landings : f.right_foot.landings))
      hits.push_back({frac_count(l), foot});
  std::sort(hits.begin(), hits.end(), [](const hit& a, const hit& b) { return a.at < b.at; });
  std::vector<hit> merged;
  for (const hit& h : hits) {
    if (!merged.empty() && h.at - merged.back().at <= o.landing_merge_beats && merged.back().foot != h.foot) {
      merged.back().foot = 2;
      continue;
    }
    merged.push_back(h);
  }

  // Per count interval: means, ranges, and the foot rhythm's Fourier components on the count
  // phase u (fractional count): the toe speeds of both feet at 1/2, 1 and 2 cycles a count and
  // their difference (left - right) at 1/2 cycle a count (which foot leads).
  std::vector<std::complex<double>> half(I), one(I), two(I), lead(I);
  std::vector<double> activity(I, k_nan);
  for (std::size_t k = 0; k < I; ++k) {
    const auto fb = std::max<std::int64_t>(grid.frame(k), static_cast<std::int64_t>(f.first_frame));
    const auto fe = std::max<std::int64_t>(grid.frame(k + 1), 0);
    if (fe <= fb) continue;
    const interval r{static_cast<std::size_t>(fb), static_cast<std::size_t>(fe)};
    c.level_leg[k] = mean_of(s.hip_height_leg, r);
    c.heading_deg[k] = mean_of(s.heading_deg, r);
    const interval whole{r.b, std::min(r.e + 1, f.num_frames)};  // up to the next count's frame
    const double da = last_finite(s.floor_a_body, whole, true) - last_finite(s.floor_a_body, whole, false);
    const double db = last_finite(s.floor_b_body, whole, true) - last_finite(s.floor_b_body, whole, false);
    c.travel_a_body[k] = da;
    c.travel_b_body[k] = db;
    // Hip sway: the hips' position along the hip line, less the count's straight-line travel.
    {
      double lo = std::numeric_limits<double>::infinity(), hi = -lo;
      const double n = static_cast<double>(whole.e - whole.b - 1);
      for (std::size_t i = whole.b; i < whole.e; ++i) {
        const double h = s.heading_deg[i] * std::numbers::pi / 180.0;
        if (!std::isfinite(h) || !std::isfinite(s.floor_a_body[i])) continue;
        const double w = n > 0 ? static_cast<double>(i - whole.b) / n : 0.0;
        const double pa = s.floor_a_body[i] - s.floor_a_body[whole.b] - w * da;
        const double pb = s.floor_b_body[i] - s.floor_b_body[whole.b] - w * db;
        const double lateral = (pa * std::sin(h) + pb * std::cos(h)) * f.body.height / f.body.leg_length;
        lo = std::min(lo, lateral), hi = std::max(hi, lateral);
      }
      c.sway_leg[k] = hi >= lo ? hi - lo : k_nan;
    }
    c.twist_deg[k] = range_of(s.chest_twist_deg, r);
    c.tilt_deg[k] = range_of(s.head_tilt_deg, r);
    c.kick_leg[k] = std::max(max_of(f.left_foot.height_leg, r), max_of(f.right_foot.height_leg, r));
    double act = 0.0;
    std::size_t used = 0;
    for (std::size_t i = r.b; i < r.e; ++i) {
      const double l = f.left_foot.speed_leg_per_s[i], rr = f.right_foot.speed_leg_per_s[i];
      if (!std::isfinite(l) || !std::isfinite(rr)) continue;
      const double u = static_cast<double>(k) +
                       (static_cast<double>(i) * f.frame_time_s - grid.time_s(k)) / grid.beat_s(k);
      const double ph = 2.0 * std::numbers::pi * u;
      half[k] += (l + rr) * std::polar(1.0, -0.5 * ph);
      one[k] += (l + rr) * std::polar(1.0, -ph);
      two[k] += (l + rr) * std::polar(1.0, -2.0 * ph);
      lead[k] += (l - rr) * std::polar(1.0, -0.5 * ph);
      act += l + rr;
      ++used;
    }
    if (used) {
      const double inv = 1.0 / static_cast<double>(used);
      half[k] *= inv, one[k] *= inv, two[k] *= inv, lead[k] *= inv;
      activity[k] = act * inv;
    }
    c.step_beat_leg_per_s[k] = std::abs(one[k]);
    c.step_phase_deg[k] = std::arg(one[k]) * 180.0 / std::numbers::pi;
  }

  // Changes: the window before count k against the window after it.
  const auto W = static_cast<std::size_t>(std::max(1, o.body_window_counts));
  // The change of a cue at k: |mean after - mean before|, blended (body_persistence) with how far
  // every count after lies beyond every count before (0 when the windows overlap: a state that
  // drifts or wanders across the count, rather than one held before and another held after).
  const auto change2 = [&](const std::vector<double>& va, const std::vector<double>* vb, std::size_t k,
                           double hold) {
    const std::size_t from = k >= W ? k - W : 0, to = std::min(I, k + W);
    const double a0 = window_mean(va, from, k), a1 = window_mean(va, k, to);
    const double b0 = vb ? window_mean(*vb, from, k) : 0.0, b1 = vb ? window_mean(*vb, k, to) : 0.0;
    if (!std::isfinite(a0) || !std::isfinite(a1) || !std::isfinite(b0) || !std::isfinite(b1)) return 0.0;
    const double mean_change = std::hypot(a1 - a0, b1 - b0);
    if (hold <= 0.0 || mean_change <= 0.0) return mean_change;
    // Each count's value along the direction of the mean change.
    const double ua = (a1 - a0) / mean_change, ub = (b1 - b0) / mean_change;
    double before_hi = -std::numeric_limits<double>::infinity(), after_lo = -before_hi;
    for (std::size_t i = from; i < to; ++i) {
      const double x = va[i] * ua + (vb ? (*vb)[i] * ub : 0.0);
      if (!std::isfinite(x)) continue;
      if (i < k)
        before_hi = std::max(before_hi, x);
      else
        after_lo = std::min(after_lo, x);
    }
    const double held = std::max(0.0, after_lo - before_hi);
    return (1.0 - hold) * mean_change + hold * held;
  };
  const auto cchange = [&](const std::vector<std::complex<double>>& v, std::size_t k) {
    const std::size_t from = k >= W ? k - W : 0, to = std::min(I, k + W);
    if (from >= k || to <= k) return 0.0;
    std::complex<double> a, b;
    for (std::size_t i = from; i < k; ++i) a += v[i];
    for (std::size_t i = k; i < to; ++i) b += v[i];
    return std::abs(b / static_cast<double>(to - k) - a / static_cast<double>(k - from));
  };
  // The ratios of one kind of change at every count, with the windows' blend `held`.
  const auto ratios_at = [&](double held, std::vector<double>* out[5]) {
    for (std::size_t k = 1; k < I; ++k) {
      const auto ch = [&](const std::vector<double>& v) { return change2(v, nullptr, k, held); };
      (*out[0])[k] = ch(c.level_leg) / o.level_step_leg;
      (*out[1])[k] = ch(c.heading_deg) / o.turn_step_deg;
      (*out[2])[k] = change2(c.travel_a_body, &c.travel_b_body, k, held) / o.travel_step_body_per_count;
      (*out[3])[k] = std::max({ch(c.sway_leg) / o.sway_step_leg, ch(c.twist_deg) / o.twist_step_deg,
                               ch(c.tilt_deg) / o.tilt_step_deg});
      (*out[4])[k] = std::max(
          {ch(c.kick_leg) / o.kick_step_leg, ch(activity) / o.foot_rhythm_step_leg_per_s,
           cchange(half, k) / o.foot_rhythm_step_leg_per_s, cchange(one, k) / o.foot_rhythm_step_leg_per_s,
           cchange(two, k) / o.foot_rhythm_step_leg_per_s, cchange(lead, k) / o.foot_rhythm_step_leg_per_s});
    }
  };
  std::vector<double>* kinds[5] = {&c.level_change, &c.turn_change, &c.travel_change, &c.isolation_change,
                                   &c.footwork_change};
  // The texture (below) is measured on the change of the window means, whatever the persistence:
  // it says how much the dance changes a kind over the take, held or not.
  std::vector<double> mean_ratio[5];
  std::vector<double>* mean_kinds[5];
  for (int i = 0; i < 5; ++i) mean_ratio[i].assign(K, 0.0), mean_kinds[i] = &mean_ratio[i];
  ratios_at(0.0, mean_kinds);
  if (o.body_persistence > 0.0)
    ratios_at(o.body_persistence, kinds);
  else
    for (int i = 0; i < 5; ++i) *kinds[i] = mean_ratio[i];
  // A kind the dance changes on most counts is its texture: scale its ratios down by its median.
  if (o.body_texture_factor > 0.0 && I > 2) {
    // The upper median of a kind's ratios over the inner counts 1 .. I-1.
    const auto inner_median = [I](const std::vector<double>& r) {
      std::vector<double> inner(r.begin() + 1, r.begin() + static_cast<std::ptrdiff_t>(I));
      std::nth_element(inner.begin(), inner.begin() + static_cast<std::ptrdiff_t>(inner.size() / 2),
                       inner.end());
      return inner[inner.size() / 2];
    };
    for (int i = 0; i < 5; ++i) {
      // Only a kind whose median change would score (over the dead zone): the synthetic dancer's
      // medians are under 0.2 with noise, so its cues are never rescaled.
      const double median = inner_median(mean_ratio[i]);
      if (!(median >= o.body_dead_zone)) continue;
      // ...and only a kind whose changes mostly drift rather than hold (body_texture_held_min).
      if (o.body_texture_held_min > 0.0 && inner_median(*kinds[i]) < o.body_texture_held_min) continue;
      const double divisor = std::max(1.0, o.body_texture_factor * median);
      for (double& x : *kinds[i]) x /= divisor;
    }
  }
  // Leading-foot switch: a single-foot landing whose previous landing, at most
  // lead_switch_max_counts before, was by the same single foot, after feet that alternated (the
  // two landings before differ), so it is a new leading foot and not a foot that always steps
  // twice. Where the landing before it lies on a count (within beta) the switch marks the count
  // the repeat lands on; otherwise the count before the repeat (a syncopated step lands on the
  // "and" after its unit's first count).
  for (std::size_t i = 2; i < merged.size(); ++i) {
    const hit& h = merged[i];
    const hit& p = merged[i - 1];
    const hit& q = merged[i - 2];
    if (h.foot == 2 || p.foot != h.foot || h.at - p.at > o.lead_switch_max_counts) continue;
    if (q.foot == 2 || q.foot == p.foot) continue;
    // Over lead_switch_short_counts, only a repeat that keeps the alternation's interval (a
    // rhythm of every other count going on with the other foot leading), within the tolerance.
    if (h.at - p.at > o.lead_switch_short_counts &&
        std::abs((h.at - p.at) - (p.at - q.at)) > o.lead_switch_interval_tolerance_counts)
      continue;
    // A rhythm on the counts marks the count the repeat lands on; a syncopated one (the landing
    // before sits off the counts by more than beta) the count before it, which its unit starts
    // on: its landings fall on the "and"s, often detected up to 0.46 count late (segmentation.h).
    const bool on_counts = std::abs(p.at - std::round(p.at)) <= o.beta_beats;
    const double at = on_counts ? std::round(h.at) : std::round(h.at - 0.5);
    if (at < 0.0 || at >= static_cast<double>(K)) continue;
    c.lead_switch[static_cast<std::size_t>(at)] = 1;
  }
  add_pose_changes(f, grid, o, c);
  add_landing_pattern(f, grid, o, c);
  const auto part = [&](double ratio, double weight, double dead_zone) {
    return weight * std::clamp((ratio - dead_zone) / (1.0 - dead_zone), 0.0, o.body_cue_cap);
  };
  const double w = o.body_cue_weight, dz = o.body_dead_zone;
  for (std::size_t k = 0; k < K; ++k) {
    c.score[k] =
        part(c.level_change[k], w, dz) + part(c.turn_change[k], w, dz) + part(c.travel_change[k], w, dz) +
        part(c.isolation_change[k], w, dz) + part(c.footwork_change[k], o.footwork_weight, dz) +
        (c.lead_switch[k] ? o.lead_switch_weight : 0.0) + part(arm_ratio(c, k), o.arm_shape_weight, dz) +
        part(foot_ratio(c, k), o.foot_pattern_weight, dz) +
        part(c.landing_pattern_change[k], o.landing_pattern_weight, dz);
  }
  return c;
}

}  // namespace dancecut
