// Quality scores of a dance (include/dancecut/quality/dance_quality.h).
#include "dancecut/quality/dance_quality.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <iomanip>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>

#include "dancecut/features/feature_set.h"
#include "dancecut/features/signal.h"
#include "dancecut/skeleton/forward_kinematics.h"

namespace dancecut {
namespace {

error file_error(error_code code, const motion& m, std::string message) {
  return with_file(make_error(code, std::move(message)), m.source);
}

int axis_index(axis a) { return a == axis::x ? 0 : a == axis::z ? 2 : 1; }

double horizontal_norm(const Eigen::Vector3d& v, int up) {
  double s = 0.0;
  for (int k = 0; k < 3; ++k)
    if (k != up) s += v[k] * v[k];
  return std::sqrt(s);
}

// Strict local minima (x[i] below both neighbours), as scipy's argrelextrema(x, np.less) which
// Bailando's and mint's scores use.
std::vector<std::size_t> strict_minima(std::span<const double> x) {
  std::vector<std::size_t> out;
  for (std::size_t i = 1; i + 1 < x.size(); ++i)
    if (x[i] < x[i - 1] && x[i] < x[i + 1]) out.push_back(i);
  return out;
}

}  // namespace

std::vector<double> floor_speeds(const poses& p, std::size_t point, int up, double rate, double unit) {
  const std::size_t n = p.num_frames;
  std::vector<double> out(n, 0.0);
  if (n < 2) return out;
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t f0 = i > 0 ? i - 1 : 0, f1 = std::min(n - 1, i + 1);
    out[i] =
        horizontal_norm(
            (p.position(f1, point) - p.position(f0, point)) * (rate / static_cast<double>(f1 - f0)), up) /
        unit;
  }
  return out;
}

std::vector<double> kinematic_beats(const poses& p, std::span<const std::size_t> points, double rate,
                                    double smoothing_s) {
  const std::size_t n = p.num_frames;
  if (n < 3 || points.empty()) return {};
  std::vector<double> speed(n, 0.0), smooth(n, 0.0);
  // Central differences: mint's and Bailando's forward difference (x[i] - x[i-1]) is the speed
  // half a frame earlier, which would move every kinematic beat half a frame late. (A scale of
  // the speed, e.g. the body's height, moves no minimum.)
  for (std::size_t i = 1; i + 1 < n; ++i) {
    double s = 0.0;
    for (std::size_t j : points) s += (p.position(i + 1, j) - p.position(i - 1, j)).norm();
    speed[i] = 0.5 * s / static_cast<double>(points.size()) * rate;
  }
  speed[0] = speed[1];
  speed[n - 1] = speed[n - 2];
  gaussian_smooth(speed, smoothing_s * rate, smooth);
  std::vector<double> out;
  for (std::size_t i : strict_minima(smooth)) out.push_back(static_cast<double>(i) / rate);
  return out;
}

std::vector<std::size_t> scored_joints(const skeleton& s) {
  std::vector<std::size_t> joints;
  for (std::size_t q = 0; q < s.num_points(); ++q)
    if (!s.end_site[q]) joints.push_back(q);
  return joints;
}

double mean_joint_jerk(const poses& p, std::span<const std::size_t> points, std::size_t f, double rate) {
  assert(f >= 2 && f + 2 < p.num_frames);
  if (points.empty()) return 0.0;
  const double r3 = rate * rate * rate;
  double sum = 0.0;
  for (std::size_t j : points) {
    const Eigen::Vector3d d = p.position(f + 2, j) - 2.0 * p.position(f + 1, j) + 2.0 * p.position(f - 1, j) -
                              p.position(f - 2, j);
    sum += 0.5 * d.norm() * r3;
  }
  return sum / static_cast<double>(points.size());
}

status quality_options::validate() const {
  const auto bad = [](const char* name, double v) {
    return make_error(error_code::value, std::string(name) + " must be a finite number > 0 s, found " +
                                             (std::isnan(v) ? std::string("nan") : std::to_string(v)));
  };
  if (!(std::isfinite(beat_sigma_s) && beat_sigma_s > 0.0)) return bad("beat_sigma_s", beat_sigma_s);
  if (!(std::isfinite(kinetic_smoothing_s) && kinetic_smoothing_s > 0.0))
    return bad("kinetic_smoothing_s", kinetic_smoothing_s);
  if (!(std::isfinite(join_window_s) && join_window_s > 0.0)) return bad("join_window_s", join_window_s);
  return ok_status();
}

double beat_align_score(std::span<const double> kinematic_s, std::span<const double> music_s, double sigma_s) {
  if (kinematic_s.empty() || music_s.empty()) return 0.0;
  std::vector<double> music(music_s.begin(), music_s.end());
  std::sort(music.begin(), music.end());
  double sum = 0.0;
  for (double t : kinematic_s) {
    const auto it = std::lower_bound(music.begin(), music.end(), t);
    double d = std::numeric_limits<double>::infinity();
    if (it != music.end()) d = std::min(d, *it - t);
    if (it != music.begin()) d = std::min(d, t - *(it - 1));
    sum += std::exp(-d * d / (2.0 * sigma_s * sigma_s));
  }
  return sum / static_cast<double>(kinematic_s.size());
}

result<dance_quality> score_dance(const motion& m, std::span<const double> music_beats_s,
                                  std::span<const double> join_times_s, const quality_options& o,
                                  const body_roles* given_roles) {
  if (status s = o.validate(); !s) return std::move(s).take_error();
  if (m.num_frames < 8 || !(m.frame_time_s > 0.0))
    return file_error(error_code::value, m,
                      "the motion has " + std::to_string(m.num_frames) + " frames; scoring a dance needs at least 8");
  for (double t : music_beats_s)
    if (!std::isfinite(t)) return file_error(error_code::value, m, "a music beat time is not finite");
  const body_roles roles = given_roles ? *given_roles : find_body_roles(m.skeleton);
  const role needed[] = {role::hips, role::left_ankle, role::right_ankle, role::left_toe, role::right_toe};
  if (status s = require_roles(m.skeleton, roles, needed); !s) return std::move(s).take_error();

  // Features: the planted state of each toe, the body measures and the analysed range (the
  // leading reference pose left out), exactly as the segmentation sees them.
  result<feature_set> fr = extract_features(m, scored_feature_options(o.takeoff_on_lift), &roles);
  if (!fr) return std::move(fr).take_error();
  const feature_set& f = *fr;
  fk_options fo;
  fo.first_frame = f.first_frame;
  fo.rotations = false;
  result<poses> pr = forward_kinematics(m, fo);
  if (!pr) return std::move(pr).take_error();
  const poses& p = *pr;
  const std::size_t n = p.num_frames;
  if (n < 8) return file_error(error_code::value, m, "fewer than 8 frames after the reference pose; nothing to score");

  const double rate = m.fps();
  const double dt = m.frame_time_s;
  const double height = f.body.height > 0.0 ? f.body.height : 1.0;
  const double leg = f.body.leg_length > 0.0 ? f.body.leg_length : height / 2.0;
  const int up = axis_index(f.body.up);
  const double t0 = static_cast<double>(f.first_frame) * dt;

  const std::vector<std::size_t> joints = scored_joints(m.skeleton);

  dance_quality q;
  q.options = o;
  q.duration_s = static_cast<double>(n - 1) * dt;
  q.music_beats = music_beats_s.size();

  // Beat Align Score: minima of the smoothed mean joint speed.
  for (double t : kinematic_beats(p, joints, rate, o.kinetic_smoothing_s))
    q.kinematic_beats_s.push_back(t0 + t);
  q.beat_align_score = beat_align_score(q.kinematic_beats_s, music_beats_s, o.beat_sigma_s);
  q.beat_align_score_music = beat_align_score(music_beats_s, q.kinematic_beats_s, o.beat_sigma_s);

  // Physical Foot Contact (EDGE): root acceleration (upward only when positive) over its maximum,
  // times both feet's horizontal speeds, each foot the slower of its ankle and toe.
  const auto hips = static_cast<std::size_t>(roles[role::hips]);
  const std::size_t foot_points[2][2] = {
      {static_cast<std::size_t>(roles[role::left_ankle]), static_cast<std::size_t>(roles[role::left_toe])},
      {static_cast<std::size_t>(roles[role::right_ankle]), static_cast<std::size_t>(roles[role::right_toe])}};
  std::vector<double> root_a(n, 0.0), feet(n, 0.0);
  double max_a = 0.0;
  for (std::size_t i = 1; i + 1 < n; ++i) {
    Eigen::Vector3d a = (p.position(i + 1, hips) - 2.0 * p.position(i, hips) + p.position(i - 1, hips)) * rate * rate;
    a[up] = std::max(a[up], 0.0);
    root_a[i] = a.norm();
    max_a = std::max(max_a, root_a[i]);
    double product = 1.0;
    for (const auto& foot : foot_points) {
      double slowest = std::numeric_limits<double>::infinity();
      for (std::size_t j : foot)
        slowest = std::min(slowest, horizontal_norm(p.position(i + 1, j) - p.position(i, j), up) * rate / leg);
      product *= slowest;
    }
    feet[i] = product;
  }
  double pfc = 0.0;
  for (std::size_t i = 1; i + 1 < n; ++i) pfc += (max_a > 0.0 ? root_a[i] / max_a : 0.0) * feet[i];
  q.physical_foot_contact = pfc / static_cast<double>(n - 2);

  // Toe slide while planted.
  double slide = 0.0;
  std::size_t planted = 0;
  const foot_signals* toes[2] = {&f.left_foot, &f.right_foot};
  const std::size_t toe_points[2] = {static_cast<std::size_t>(roles[role::left_toe]),
                                     static_cast<std::size_t>(roles[role::right_toe])};
  for (int side = 0; side < 2; ++side) {
    const std::vector<double> speed = floor_speeds(p, toe_points[side], up, rate, leg);
    for (std::size_t i = 1; i + 1 < n; ++i) {
      if (!toes[side]->contact[f.first_frame + i]) continue;
      slide += speed[i];
      ++planted;
    }
  }
  q.toe_slide_leg_per_s = planted > 0 ? slide / static_cast<double>(planted) : 0.0;

  // Seam jerk ratio.
  q.joins = join_times_s.size();
  if (!join_times_s.empty() && n > 5) {
    std::vector<double> joins(join_times_s.begin(), join_times_s.end());
    std::sort(joins.begin(), joins.end());
    double at = 0.0, away = 0.0;
    std::size_t n_at = 0, n_away = 0;
    // Only the frames the units cover: between the first and the last music beat when beats are
    // given (a composed dance's lead-in before count 0 holds still, and its jerk-free frames would
    // count as "inside the units" and inflate the ratio).
    double from_s = -std::numeric_limits<double>::infinity(), to_s = std::numeric_limits<double>::infinity();
    if (!music_beats_s.empty()) {
      const auto [lo, hi] = std::minmax_element(music_beats_s.begin(), music_beats_s.end());
      from_s = *lo;
      to_s = *hi;
    }
    for (std::size_t i = 2; i + 2 < n; ++i) {
      const double t = t0 + static_cast<double>(i) * dt;
      if (t < from_s || t > to_s) continue;
      const auto it = std::lower_bound(joins.begin(), joins.end(), t);
      double d = std::numeric_limits<double>::infinity();
      if (it != joins.end()) d = std::min(d, *it - t);
      if (it != joins.begin()) d = std::min(d, t - *(it - 1));
      const double jerk = mean_joint_jerk(p, joints, i, rate) / height;
      if (d <= o.join_window_s) {
        at += jerk;
        ++n_at;
      } else {
        away += jerk;
        ++n_away;
      }
    }
    q.jerk_at_joins_height_per_s3 = n_at ? at / static_cast<double>(n_at) : 0.0;
    q.jerk_elsewhere_height_per_s3 = n_away ? away / static_cast<double>(n_away) : 0.0;
    q.seam_jerk_ratio = q.jerk_elsewhere_height_per_s3 > 0.0 ? q.jerk_at_joins_height_per_s3 / q.jerk_elsewhere_height_per_s3 : 0.0;
  }
  return q;
}

feature_options scored_feature_options(bool takeoff_on_lift) {
  feature_options fo;
  fo.contact.takeoff_on_lift = takeoff_on_lift;
  return fo;
}

std::string dance_quality_json(const dance_quality& q, int indent) {
  nlohmann::ordered_json j;
  j["format"] = "dancecut-quality";
  j["version"] = 1;
  j["duration_s"] = q.duration_s;
  j["music_beats"] = q.music_beats;
  j["kinematic_beats"] = q.kinematic_beats_s.size();
  j["beat_align_score"] = q.beat_align_score;
  j["beat_align_score_music"] = q.beat_align_score_music;
  j["physical_foot_contact_leg2_per_s2"] = q.physical_foot_contact;
  j["toe_slide_leg_per_s"] = q.toe_slide_leg_per_s;
  j["joins"] = q.joins;
  j["seam_jerk_ratio"] = q.seam_jerk_ratio;
  j["jerk_at_joins_height_per_s3"] = q.jerk_at_joins_height_per_s3;
  j["jerk_elsewhere_height_per_s3"] = q.jerk_elsewhere_height_per_s3;
  j["parameters"] = {{"beat_sigma_s", q.options.beat_sigma_s},
                     {"kinetic_smoothing_s", q.options.kinetic_smoothing_s},
                     {"join_window_s", q.options.join_window_s},
                     {"takeoff_on_lift", q.options.takeoff_on_lift}};
  return j.dump(indent);
}

}  // namespace dancecut
