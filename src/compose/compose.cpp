// Composing a dance from cut units (include/dancecut/compose/compose.h, docs/compose.md).
#include "dancecut/compose/compose.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <numbers>
#include <optional>
#include <set>

#include "dancecut/compose/mirror.h"
#include "dancecut/core/format.h"
#include "dancecut/core/time.h"
#include "dancecut/features/feature_set.h"
#include "dancecut/quality/dance_quality.h"
#include "dancecut/skeleton/body.h"
#include "dancecut/skeleton/euler.h"
#include "dancecut/skeleton/forward_kinematics.h"
#include "dancecut/tempo/motion_novelty.h"

namespace dancecut {
namespace {

constexpr double k_deg = std::numbers::pi / 180.0;
constexpr std::size_t k_phrase = 8;
constexpr double k_inf = std::numeric_limits<double>::infinity();

error value_error(std::string message) { return make_error(error_code::value, std::move(message)); }

bool same_skeleton(const skeleton& a, const skeleton& b) {
  return a.names == b.names && a.parents == b.parents && a.channels == b.channels && a.channel_count == b.channel_count;
}

int up_index(axis a) { return a == axis::x ? 0 : a == axis::z ? 2 : 1; }

Eigen::Vector3d unit_axis(int a) {
  Eigen::Vector3d v = Eigen::Vector3d::Zero();
  v[a] = 1.0;
  return v;
}

Eigen::Vector3d on_floor(Eigen::Vector3d v, int up) {
  v[up] = 0.0;
  return v;
}

// Signed angle (radians) about `up` turning direction a onto b (both on the floor).
double yaw_between(const Eigen::Vector3d& a, const Eigen::Vector3d& b, int up) {
  return std::atan2(a.cross(b).dot(unit_axis(up)), a.dot(b));
}

// Rotation vector (axis times angle, radians) of the shortest rotation q represents.
Eigen::Vector3d rotation_vector(Eigen::Quaterniond q) {
  if (q.w() < 0.0) q.coeffs() = -q.coeffs();
  const Eigen::AngleAxisd aa(q.normalized());
  return aa.axis() * aa.angle();
}

Eigen::Quaterniond from_rotation_vector(const Eigen::Vector3d& r) {
  const double angle = r.norm();
  if (angle < 1e-12) return Eigen::Quaterniond::Identity();
  return Eigen::Quaterniond(Eigen::AngleAxisd(angle, r / angle));
}

// Perlin's quintic smootherstep: 0 to 1 with zero first and second derivatives at both ends.
double smootherstep(double x) {
  x = std::clamp(x, 0.0, 1.0);
  return x * x * x * (x * (6.0 * x - 15.0) + 10.0);
}

// SplitMix64 of a few words: the seeded jitter, the same for the same inputs.
double hash_unit(std::uint64_t a, std::uint64_t b, std::uint64_t c) {
  std::uint64_t z = a * 0x9E3779B97F4A7C15ull ^ (b + 0x632BE59BD9B4E019ull) * 0xBF58476D1CE4E5B9ull ^ c;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  z ^= z >> 31;
  return static_cast<double>(z >> 11) * 0x1.0p-53;
}

// What a take gives the composer, computed once per take: world positions of every point, the
// toes' planted state, the body's size and facing.
struct take_analysis {
  poses fk;
  body_roles roles;
  body_measures body;
  std::vector<std::uint8_t> planted[2];  // per motion frame, left and right toe
  std::vector<double> toe_floor_speed[2];  // per motion frame, the toe's horizontal speed, leg lengths/s
  std::vector<double> motion_beats_s;    // kinematic beats (quality/dance_quality.h), take seconds
  bool usable = false;
};

Eigen::Vector3d facing_of(const take_analysis& a, std::size_t frame, int up) {
  const auto lh = static_cast<std::size_t>(a.roles[role::left_hip]);
  const auto rh = static_cast<std::size_t>(a.roles[role::right_hip]);
  const Eigen::Vector3d lateral = a.fk.position(frame, lh) - a.fk.position(frame, rh);
  Eigen::Vector3d f = on_floor(lateral.cross(unit_axis(up)), up);
  const double n = f.norm();
  return n > 1e-9 ? Eigen::Vector3d(f / n) : unit_axis(up == 2 ? 1 : 2);
}

// A unit and its join descriptors (docs/compose.md).
struct unit_info {
  std::size_t take = 0, segment = 0, id = 0;
  std::size_t source = 0;  // index into prepared::sources (a take or a take's mirror image)
  bool mirrored = false;
  std::size_t first_count = 0, num_counts = 0;
  std::size_t first_frame = 0, last_frame = 0;  // source frames of its first and last count
  std::vector<double> count_s;  // source time of each of its counts (num_counts + 1): grid or motion beat
  std::vector<double> start_pose, end_pose, start_vel, end_vel;  // body frame, body heights (/s)
  std::vector<std::vector<double>> count_poses;  // body frame at each of its counts (with same_movement_height)
  double start_beat_s = 0.0, end_beat_s = 0.0;
  bool start_planted[2] = {false, false}, end_planted[2] = {false, false};
  // The Beat Align Score of the unit's own motion beats (count_s.front() .. count_s.back()) on
  // its own counts (the scorer's kernel); -1 when no motion beat falls inside the unit.
  double beat_align = -1.0;
};

// The plan's slot of unit `u` placed at target count `count` (frames and join cost set by the caller).
compose_slot slot_of(const unit_info& u, std::size_t count) {
  compose_slot slot;
  slot.take = u.take;
  slot.mirrored = u.mirrored;
  slot.segment = u.segment;
  slot.unit_id = u.id;
  slot.target_first_count = count;
  slot.num_counts = u.num_counts;
  slot.source_first_count = u.first_count;
  slot.source_first_frame = static_cast<std::int64_t>(u.first_frame);
  slot.source_end_frame = static_cast<std::int64_t>(u.last_frame);
  return slot;
}

// Joint positions relative to the root point in the heading frame at `frame`, in body heights.
std::vector<double> body_frame_pose(const take_analysis& a, std::size_t frame, int up) {
  const Eigen::Vector3d f = facing_of(a, frame, up);
  const double yaw = yaw_between(f, unit_axis(up == 2 ? 1 : 2), up);
  const Eigen::Matrix3d r = Eigen::AngleAxisd(yaw, unit_axis(up)).toRotationMatrix();
  const std::size_t np = a.fk.num_points;
  const Eigen::Vector3d root = a.fk.position(frame, 0);
  const double h = a.body.height > 0.0 ? a.body.height : 1.0;
  std::vector<double> out(3 * np);
  for (std::size_t p = 0; p < np; ++p) {
    const Eigen::Vector3d v = r * (a.fk.position(frame, p) - root) / h;
    for (int k = 0; k < 3; ++k) out[3 * p + static_cast<std::size_t>(k)] = v[k];
  }
  return out;
}

std::vector<double> body_frame_velocity(const take_analysis& a, std::size_t frame, double dt, int up) {
  const std::size_t n = a.fk.num_frames;
  const std::size_t f0 = frame > 0 ? frame - 1 : 0, f1 = std::min(n - 1, frame + 1);
  std::vector<double> p0 = body_frame_pose(a, f0, up), p1 = body_frame_pose(a, f1, up);
  const double span = static_cast<double>(f1 - f0) * dt;
  for (std::size_t i = 0; i < p0.size(); ++i) p1[i] = span > 0.0 ? (p1[i] - p0[i]) / span : 0.0;
  return p1;
}

// Where a take's dancer comes to rest for good: the start (take seconds) of the take's latest
// hold that reaches into the last `search_share` of its frames and lasts `closing_s`; a negative
// value when there is none. A hold is a run of frames from each of which the body's points stay
// within `displacement_height` body heights of their place there (their mean distance, relative
// to the root) for k_dance_start_sustain_s (the dance start's 1 s).
// What follows it (the closing pose, a walk off the stage) is not the choreography; a shorter
// hold that the dance goes on after is (a freeze).
double closing_hold_start_s(const take_analysis& a, double dt, double closing_s, double displacement_height,
                            double search_share) {
  const std::size_t n = a.fk.num_frames, np = a.fk.num_points;
  const auto w = static_cast<std::size_t>(std::llround(k_dance_start_sustain_s / dt));
  if (w < 1 || n <= w + 1 || np == 0) return -1.0;
  const double h = a.body.height > 0.0 ? a.body.height : 1.0;
  const double limit = displacement_height * h * static_cast<double>(np);
  const auto first = static_cast<std::size_t>(std::floor((1.0 - search_share) * static_cast<double>(n)));
  const auto displacement = [&](std::size_t f, std::size_t g) {  // summed over the points
    const Eigen::Vector3d rf = a.fk.position(f, 0), rg = a.fk.position(g, 0);
    double d = 0.0;
    for (std::size_t q = 0; q < np; ++q)
      d += ((a.fk.position(g, q) - rg) - (a.fk.position(f, q) - rf)).norm();
    return d;
  };
  const auto holds = [&](std::size_t f) {  // the pose at f is held for the next w frames
    for (std::size_t g = f + 1; g <= f + w; ++g)
      if (displacement(f, g) > limit) return false;
    return true;
  };
  // From the end back: the latest hold reaching into the search span that lasts closing_s (a
  // shorter one, e.g. a still end after a walk-off or a freeze, is passed over).
  for (std::size_t last = n - w; last-- > first;) {
    if (!holds(last)) continue;
    std::size_t start = last;
    while (start > 0 && holds(start - 1)) --start;
    const std::size_t end = last + w;  // the hold's last frame
    if (static_cast<double>(end - start) * dt >= closing_s) return static_cast<double>(start) * dt;
    if (start <= first) break;
    last = start;  // on before this hold
  }
  return -1.0;
}

double mean_sq(const std::vector<double>& a, const std::vector<double>& b, double scale_b = 1.0, double scale_a = 1.0) {
  double s = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const double d = a[i] * scale_a - b[i] * scale_b;
    s += d * d;
  }
  return a.empty() ? 0.0 : s / static_cast<double>(a.size() / 3);
}

struct prepared {
  std::vector<const compose_take*> sources;  // the takes, then the mirror images of those that mirror
  std::vector<std::size_t> source_take;      // per source, the index of its take
  std::vector<std::unique_ptr<compose_take>> mirror_images;  // owned
  std::vector<take_analysis> takes;                          // per source
  std::vector<unit_info> units;
  std::vector<std::uint8_t> same_movement;  // units x units, 1 where two dance the same movement (or empty)
  std::vector<std::string> notes;
  int up = 1;
};

// The analysis a source needs (world positions, toe contact, body); fails with the features' or
// forward kinematics' error.
result<take_analysis> analyse_take(const compose_take& take, bool takeoff_on_lift) {
  take_analysis a;
  a.roles = find_body_roles(take.dance.skeleton);
  result<feature_set> f = extract_features(take.dance, scored_feature_options(takeoff_on_lift), &a.roles);
  if (!f) return std::move(f).take_error();
  a.body = f->body;
  a.planted[0] = f->left_foot.contact;
  a.planted[1] = f->right_foot.contact;
  fk_options fo;
  fo.rotations = false;
  result<poses> p = forward_kinematics(take.dance, fo);
  if (!p) return std::move(p).take_error();
  a.fk = std::move(*p);
  // The toes' horizontal speed (the toe slide's kernel), what the foot hold compares with
  // foot_hold_max_speed: once per take, not per output frame.
  const int up = up_index(a.body.up);
  for (int side = 0; side < 2; ++side)
    a.toe_floor_speed[side] =
        floor_speeds(a.fk, static_cast<std::size_t>(a.roles[side == 0 ? role::left_toe : role::right_toe]),
                     up, take.dance.fps(), a.body.leg_length);
  a.motion_beats_s = kinematic_beats(a.fk, scored_joints(take.dance.skeleton), take.dance.fps(),
                                     quality_options{}.kinetic_smoothing_s);
  a.usable = true;
  return a;
}

// The source times of counts first..first+n of a take: each the grid's, or the motion beat
// nearest it when one lies within `shift_beats` of the count's grid interval (the shorter of the
// two around it), unless that makes the interval from the count before more than `max_slowdown`
// longer than the grid's, or shorter than half the shorter grid interval (then the grid's). Only
// a moved count is checked: a count left on the grid after a moved one may still make its
// interval up to `shift_beats` longer than the grid's.
std::vector<double> unit_counts(const count_grid& grid, std::span<const double> beats, std::size_t first,
                                std::size_t n, double shift_beats, double max_slowdown) {
  std::vector<double> out(n + 1);
  for (std::size_t k = 0; k <= n; ++k) {
    const std::size_t c = first + k;
    const double g = grid.time_s(c);
    out[k] = g;
    if (shift_beats <= 0.0) continue;
    double interval = c + 1 < grid.size() ? grid.time_s(c + 1) - g : k_inf;
    if (c > 0) interval = std::min(interval, g - grid.time_s(c - 1));
    if (!std::isfinite(interval) || interval <= 0.0) continue;
    const auto it = std::lower_bound(beats.begin(), beats.end(), g);
    double best = g, d_best = shift_beats * interval;
    if (it != beats.end() && *it - g <= d_best) best = *it, d_best = *it - g;
    if (it != beats.begin() && g - *(it - 1) <= d_best) best = *(it - 1);
    if (k > 0 && (best < out[k - 1] + 0.5 * interval ||
                  best - out[k - 1] > (1.0 + max_slowdown) * (g - grid.time_s(c - 1))))
      best = g;
    out[k] = best;
  }
  return out;
}

result<prepared> prepare(std::span<const compose_take> takes, const compose_options& o) {
  prepared out;
  if (takes.empty()) return make_error(error_code::missing, "no takes to compose from");
  const skeleton& ref = takes[0].dance.skeleton;
  const std::set<std::size_t> excluded(o.exclude.begin(), o.exclude.end());
  for (std::size_t t = 0; t < takes.size(); ++t) {
    const compose_take& take = takes[t];
    out.sources.push_back(&take);
    out.source_take.push_back(t);
    out.takes.emplace_back();
    if (!same_skeleton(take.dance.skeleton, ref)) {
      out.notes.push_back(take.name + ": left out, its skeleton differs from " + takes[0].name +
                          "'s (units are not retargeted)");
      continue;
    }
    result<take_analysis> a = analyse_take(take, o.takeoff_on_lift);
    if (!a) {
      out.notes.push_back(take.name + ": left out (" + a.error().message + ")");
      continue;
    }
    out.takes.back() = std::move(*a);
    if (t == 0) out.up = up_index(out.takes.back().body.up);
  }
  if (!out.takes[0].usable) return make_error(error_code::missing, takes[0].name + ": " + out.notes.front());
  if (o.mirror) {
    for (std::size_t t = 0; t < takes.size(); ++t) {
      if (!out.takes[t].usable) continue;
      result<mirror_map> map = find_mirror_map(takes[t].dance.skeleton, out.takes[t].roles);
      if (!map) {
        out.notes.push_back(takes[t].name + ": no mirrored units (" + map.error().message + ")");
        continue;
      }
      // The image: the take's grid, segments and names with the mirrored motion (the take's
      // own motion is not copied).
      auto image = std::make_unique<compose_take>();
      image->name = takes[t].name;
      image->grid = takes[t].grid;
      image->segments = takes[t].segments;
      image->library_ids = takes[t].library_ids;
      image->dance = mirror_motion(takes[t].dance, *map);
      result<take_analysis> a = analyse_take(*image, o.takeoff_on_lift);
      if (!a) {
        out.notes.push_back(takes[t].name + ": no mirrored units (" + a.error().message + ")");
        continue;
      }
      out.sources.push_back(image.get());
      out.source_take.push_back(t);
      out.takes.push_back(std::move(*a));
      out.mirror_images.push_back(std::move(image));
    }
  }
  for (std::size_t src = 0; src < out.sources.size(); ++src) {
    const take_analysis& a = out.takes[src];
    if (!a.usable) continue;
    const compose_take& take = *out.sources[src];
    const std::size_t t = out.source_take[src];
    const double rest_s = o.closing_hold_s > 0.0
                              ? closing_hold_start_s(a, take.dance.frame_time_s, o.closing_hold_s,
                                                     o.closing_hold_height, o.closing_hold_search_share)
                              : -1.0;
    std::size_t after_rest = 0;
    for (std::size_t s = 0; s < take.segments.size(); ++s) {
      const segment_span& seg = take.segments[s];
      const std::size_t len = seg.end_count - seg.start_count;
      if (len < 1 || len > k_phrase || seg.end_count >= take.grid.size()) continue;
      unit_info u;
      u.take = t;
      u.source = src;
      u.mirrored = src >= takes.size();
      u.segment = s;
      u.id = compose_unit_id(t, s);
      if (excluded.count(u.id)) continue;
      u.first_count = seg.start_count;
      u.num_counts = len;
      u.count_s = unit_counts(take.grid, a.motion_beats_s, seg.start_count, len, o.motion_beat_shift_beats,
                              o.motion_beat_max_slowdown);
      // A unit that ends more than half a beat into the closing hold is not choreography.
      if (rest_s >= 0.0 && u.count_s.back() > rest_s + 0.5 * take.grid.beat_s(seg.end_count - 1)) {
        ++after_rest;
        continue;
      }
      const auto frame_of = [&](double time_s) {
        return static_cast<std::size_t>(
            std::clamp<std::int64_t>(frame_at(time_s, take.dance.frame_time_s, rounding::nearest), 0,
                                     static_cast<std::int64_t>(a.fk.num_frames - 1)));
      };
      u.first_frame = frame_of(u.count_s.front());  // the grid's frame when the count was not moved
      u.last_frame = frame_of(u.count_s.back());
      if (u.last_frame <= u.first_frame) continue;
      const double dt = take.dance.frame_time_s;
      u.start_pose = body_frame_pose(a, u.first_frame, out.up);
      u.end_pose = body_frame_pose(a, u.last_frame, out.up);
      u.start_vel = body_frame_velocity(a, u.first_frame, dt, out.up);
      u.end_vel = body_frame_velocity(a, u.last_frame, dt, out.up);
      if (o.same_movement_height > 0.0)  // only the same-movement test reads them
        for (double c : u.count_s) u.count_poses.push_back(body_frame_pose(a, frame_of(c), out.up));
      u.start_beat_s = take.grid.beat_s(seg.start_count);
      u.end_beat_s = take.grid.beat_s(seg.end_count - 1);
      if (o.rhythm_weight > 0.0) {
        const auto lo = std::lower_bound(a.motion_beats_s.begin(), a.motion_beats_s.end(), u.count_s.front());
        const auto hi = std::lower_bound(lo, a.motion_beats_s.end(), u.count_s.back());
        if (hi > lo)
          u.beat_align = beat_align_score(std::span<const double>(&*lo, static_cast<std::size_t>(hi - lo)),
                                          u.count_s, quality_options{}.beat_sigma_s);
      }
      for (int side = 0; side < 2; ++side) {
        u.start_planted[side] = a.planted[side][u.first_frame] != 0;
        u.end_planted[side] = a.planted[side][u.last_frame] != 0;
      }
      out.units.push_back(std::move(u));
    }
    if (after_rest > 0 && src < takes.size())
      out.notes.push_back(
          take.name + ": " + std::to_string(after_rest) + " unit(s) from " + format_fixed(rest_s, 2) +
          " s on left out: the dancer holds still there for good (the closing pose; what follows "
          "is no choreography)");
  }
  // One movement, many units: the same counts danced by another performer of the choreography,
  // a symmetric unit's own mirror image, a figure the choreography repeats. Two units of one
  // length whose body-frame poses at their counts lie within same_movement_height (RMS over the
  // points and counts, body heights) dance the same movement, and the search never places one
  // after the other (compose.h; off by default). Pairwise, not transitive: chained, a library's
  // units of one length became one movement.
  if (o.same_movement_height > 0.0) {
    const std::size_t nu = out.units.size();
    out.same_movement.assign(nu * nu, 0);
    const double limit = o.same_movement_height * o.same_movement_height;
    for (std::size_t a = 0; a < nu; ++a) {
      const unit_info& x = out.units[a];
      for (std::size_t b = a + 1; b < nu; ++b) {
        const unit_info& y = out.units[b];
        if (x.num_counts != y.num_counts) continue;
        // Within the limit on average over the counts: the ends first (cheap to reject).
        const double total_limit = limit * static_cast<double>(x.count_poses.size());
        double d = mean_sq(x.start_pose, y.start_pose);
        if (d > total_limit) continue;
        d += mean_sq(x.end_pose, y.end_pose);
        for (std::size_t c = 1; c + 1 < x.count_poses.size() && d <= total_limit; ++c)
          d += mean_sq(x.count_poses[c], y.count_poses[c]);
        if (d <= total_limit) out.same_movement[a * nu + b] = out.same_movement[b * nu + a] = 1;
      }
    }
  }
  if (out.units.empty())
    return make_error(error_code::missing, "the takes hold no unit of 1 to 8 counts to compose from (after exclusions)");
  return out;
}

// The beam search over counts (compose.h, step 2).
struct beam_state {
  double cost = 0.0;
  std::int64_t parent = -1;  // index into the arena
  std::uint32_t unit = 0;    // index into units
  std::uint32_t position = 0;
  double join = 0.0;
  std::vector<std::uint32_t> used;  // sorted reuse keys of the units on the path (with repeats)
};

std::vector<std::vector<std::size_t>> search(const prepared& p, const compose_options& o,
                                             std::vector<std::vector<double>>& joins_out, std::vector<double>& totals) {
  const std::size_t nu = p.units.size();
  const double target_beat = 60.0 / o.bpm;
  // Join cost matrix: end of a -> start of b, velocities retimed to the target tempo.
  std::vector<double> join(nu * nu, 0.0);
  for (std::size_t a = 0; a < nu; ++a) {
    const unit_info& ua = p.units[a];
    for (std::size_t b = 0; b < nu; ++b) {
      const unit_info& ub = p.units[b];
      const double pose = mean_sq(ua.end_pose, ub.start_pose);
      // The velocity term only when it is weighed (0 by default: it is half the table's work).
      const double vel =
          o.velocity_weight > 0.0
              ? mean_sq(ua.end_vel, ub.start_vel, ub.start_beat_s / target_beat, ua.end_beat_s / target_beat)
              : 0.0;
      join[a * nu + b] = pose + o.velocity_weight * vel;
    }
  }
  std::vector<double> sorted_join = join;
  std::nth_element(sorted_join.begin(), sorted_join.begin() + static_cast<std::ptrdiff_t>(sorted_join.size() / 2),
                   sorted_join.end());
  const double median_join = std::max(1e-9, sorted_join[sorted_join.size() / 2]);
  const double jitter_scale = o.jitter * median_join;
  // Per unit, rhythm_weight x its counts x (1 - its own Beat Align Score): per count, so that the
  // term does not favour long units (charged per unit, it made dances of few long, unaligned
  // units; docs/compose.md, "A rhythm term"). A unit with no motion beat of its own adds none to
  // the dance's score's mean and is charged the median unit's.
  std::vector<double> rhythm(nu, 0.0);
  if (o.rhythm_weight > 0.0) {
    std::vector<double> aligns;
    for (const unit_info& u : p.units)
      if (u.beat_align >= 0.0) aligns.push_back(u.beat_align);
    double median = 0.0;
    if (!aligns.empty()) {
      std::nth_element(aligns.begin(), aligns.begin() + static_cast<std::ptrdiff_t>(aligns.size() / 2),
                       aligns.end());
      median = aligns[aligns.size() / 2];
    }
    for (std::size_t u = 0; u < nu; ++u)
      rhythm[u] = o.rhythm_weight * median_join * static_cast<double>(p.units[u].num_counts) *
                  (1.0 - (p.units[u].beat_align >= 0.0 ? p.units[u].beat_align : median));
  }

  // Per unit, the unit that followed it in its take (the same source), if any. (Charged per unit:
  // charged for any unit of the same movement, whichever performer, it moved the units' choice so
  // that dances composed on the takes' estimated grids read 9 % fast, 0 of 21 Perfume dances
  // within the tempo floor; docs/compose.md, "One movement, many units".)
  std::vector<std::size_t> successor(nu, nu);
  {
    std::map<std::pair<std::size_t, std::size_t>, std::size_t> by_start;  // (source, first count) -> unit
    for (std::size_t u = 0; u < nu; ++u) by_start[{p.units[u].source, p.units[u].first_count}] = u;
    for (std::size_t u = 0; u < nu; ++u) {
      const auto it = by_start.find({p.units[u].source, p.units[u].first_count + p.units[u].num_counts});
      if (it != by_start.end()) successor[u] = it->second;
    }
  }
  // Per unit, the unit the variety cost counts it as: itself, or with variety_both_sides its id
  // (a unit and its mirror image, danced on both sides, danced twice; counted apart, the Perfume
  // dances danced aachan's, kashiyuka's and nocchi's counts 92-96, each on both sides, four to six
  // times in a row; docs/compose.md, "Both sides are one unit").
  std::vector<std::uint32_t> reuse_key(nu);
  {
    std::map<std::size_t, std::uint32_t> first_of_id;
    for (std::size_t u = 0; u < nu; ++u)
      reuse_key[u] = o.variety_both_sides
                         ? first_of_id.try_emplace(p.units[u].id, static_cast<std::uint32_t>(u)).first->second
                         : static_cast<std::uint32_t>(u);
  }
  const std::size_t n = o.counts;
  std::vector<beam_state> arena;
  std::vector<std::vector<beam_state>> pending(n + 1);
  std::vector<std::vector<std::int64_t>> kept(n + 1);
  // Position 0: every unit may start.
  for (std::size_t u = 0; u < nu; ++u) {
    if (p.units[u].num_counts > k_phrase) continue;
    beam_state s;
    s.unit = static_cast<std::uint32_t>(u);
    s.position = static_cast<std::uint32_t>(p.units[u].num_counts);
    s.cost = rhythm[u] + jitter_scale * hash_unit(o.seed, 0, u);
    s.used = {reuse_key[u]};
    pending[p.units[u].num_counts].push_back(std::move(s));
  }
  for (std::size_t pos = 1; pos <= n; ++pos) {
    std::vector<beam_state>& cand = pending[pos];
    if (cand.empty()) continue;
    const std::size_t keep = std::min(o.beam, cand.size());
    std::partial_sort(cand.begin(), cand.begin() + static_cast<std::ptrdiff_t>(keep), cand.end(),
                      [](const beam_state& a, const beam_state& b) { return a.cost < b.cost; });
    for (std::size_t i = 0; i < keep; ++i) {
      // Only survivors carry the list of units on their path (copying it for every candidate
      // would be the search's largest cost).
      beam_state& c = cand[i];
      if (c.parent >= 0) {
        c.used = arena[static_cast<std::size_t>(c.parent)].used;
        const std::uint32_t key = reuse_key[c.unit];
        c.used.insert(std::upper_bound(c.used.begin(), c.used.end(), key), key);
      }
      kept[pos].push_back(static_cast<std::int64_t>(arena.size()));
      arena.push_back(std::move(c));
    }
    std::vector<beam_state>().swap(cand);
    if (pos == n) break;
    const std::size_t room = k_phrase - pos % k_phrase;
    const std::size_t phrase = pos / k_phrase;
    const int repeats = phrase < o.repeat_of.size() ? o.repeat_of[phrase] : -1;
    for (std::int64_t si : kept[pos]) {
      const beam_state& s = arena[static_cast<std::size_t>(si)];
      if (repeats >= 0) {
        // A repeated phrase: the unit that started at the same count of the phrase it repeats,
        // on this path (the same tiling by induction), at no variety cost.
        const std::size_t want = static_cast<std::size_t>(repeats) * k_phrase + pos % k_phrase;
        std::int64_t k = si;
        while (k >= 0 && arena[static_cast<std::size_t>(k)].position -
                                 p.units[arena[static_cast<std::size_t>(k)].unit].num_counts !=
                             want)
          k = arena[static_cast<std::size_t>(k)].parent;
        if (k < 0) continue;
        const std::uint32_t u = arena[static_cast<std::size_t>(k)].unit;
        beam_state next;
        next.join = join[s.unit * nu + u];
        next.cost = s.cost + next.join + rhythm[u] + jitter_scale * hash_unit(o.seed, pos, u * 131 + s.unit);
        next.parent = si;
        next.unit = u;
        next.position = static_cast<std::uint32_t>(pos + p.units[u].num_counts);
        pending[next.position].push_back(std::move(next));
        continue;
      }
      for (std::size_t u = 0; u < nu; ++u) {
        const std::size_t len = p.units[u].num_counts;
        if (len > room || u == s.unit || pos + len > n) continue;
        if (!p.same_movement.empty() && p.same_movement[s.unit * nu + u]) continue;
        const double j = join[s.unit * nu + u];
        const auto uses = std::equal_range(s.used.begin(), s.used.end(), reuse_key[u]);
        const double reuse = o.variety * static_cast<double>(uses.second - uses.first) +
                             (successor[s.unit] == u ? o.continuation_cost : 0.0);
        beam_state next;
        next.join = j;
        next.cost = s.cost + j + reuse + rhythm[u] + jitter_scale * hash_unit(o.seed, pos, u * 131 + s.unit);
        next.parent = si;
        next.unit = static_cast<std::uint32_t>(u);
        next.position = static_cast<std::uint32_t>(pos + len);
        pending[pos + len].push_back(std::move(next));
      }
    }
  }
  std::vector<std::vector<std::size_t>> out;
  std::set<std::vector<std::size_t>> seen;
  for (std::int64_t si : kept[n]) {
    std::vector<std::size_t> seq;
    std::vector<double> joins;
    for (std::int64_t k = si; k >= 0; k = arena[static_cast<std::size_t>(k)].parent) {
      seq.push_back(arena[static_cast<std::size_t>(k)].unit);
      joins.push_back(arena[static_cast<std::size_t>(k)].join);
    }
    std::reverse(seq.begin(), seq.end());
    std::reverse(joins.begin(), joins.end());
    if (!seen.insert(seq).second) continue;
    out.push_back(seq);
    joins_out.push_back(joins);
    totals.push_back(arena[static_cast<std::size_t>(si)].cost);
    if (out.size() >= o.alternatives) break;
  }
  return out;
}

// Output frames as local rotations of every point plus every channel value (positions linear).
struct frames_buffer {
  std::size_t num_frames = 0, num_points = 0, num_channels = 0;
  std::vector<Eigen::Quaterniond> locals;  // frames x points
  std::vector<double> values;              // frames x channels
  Eigen::Quaterniond& local(std::size_t f, std::size_t p) { return locals[f * num_points + p]; }
  const Eigen::Quaterniond& local(std::size_t f, std::size_t p) const { return locals[f * num_points + p]; }
  // Frames first..last (inclusive) as a buffer of their own, and back.
  frames_buffer copy_frames(std::size_t first, std::size_t last) const {
    frames_buffer c;
    c.num_frames = last - first + 1;
    c.num_points = num_points;
    c.num_channels = num_channels;
    c.locals.assign(locals.begin() + static_cast<std::ptrdiff_t>(first * num_points),
                    locals.begin() + static_cast<std::ptrdiff_t>((last + 1) * num_points));
    c.values.assign(values.begin() + static_cast<std::ptrdiff_t>(first * num_channels),
                    values.begin() + static_cast<std::ptrdiff_t>((last + 1) * num_channels));
    return c;
  }
  void restore_frames(const frames_buffer& c, std::size_t first) {
    std::copy(c.locals.begin(), c.locals.end(),
              locals.begin() + static_cast<std::ptrdiff_t>(first * num_points));
    std::copy(c.values.begin(), c.values.end(),
              values.begin() + static_cast<std::ptrdiff_t>(first * num_channels));
  }
};

// World positions of every point in frames first..last of `b`, from its local rotations and its
// translation channels (added to a root's OFFSET, replacing another point's, as the BVH reader's
// forward kinematics does).
poses buffer_poses(const frames_buffer& b, const skeleton& sk, std::size_t first, std::size_t last) {
  poses out;
  out.num_frames = last - first + 1;
  out.num_points = b.num_points;
  out.first_frame = first;
  out.positions.resize(out.num_frames * out.num_points);
  std::vector<Eigen::Quaterniond> world(b.num_points);
  for (std::size_t f = first; f <= last; ++f) {
    for (std::size_t p = 0; p < b.num_points; ++p) {
      Eigen::Vector3d offset(sk.offsets[p][0], sk.offsets[p][1], sk.offsets[p][2]);
      const int parent = sk.parents[p];
      for (std::uint32_t c = sk.channel_begin[p]; c < sk.channel_begin[p] + sk.channel_count[p]; ++c) {
        if (is_rotation(sk.channels[c])) continue;
        const double v = b.values[f * b.num_channels + c];
        const int axis = channel_axis(sk.channels[c]);
        offset[axis] = parent < 0 ? offset[axis] + v : v;
      }
      Eigen::Vector3d& pos = out.positions[(f - first) * out.num_points + p];
      if (parent < 0) {
        world[p] = b.local(f, p);
        pos = offset;
      } else {
        const auto pp = static_cast<std::size_t>(parent);
        world[p] = world[pp] * b.local(f, p);
        pos = out.positions[(f - first) * out.num_points + pp] + world[pp] * offset;
      }
    }
  }
  return out;
}

// Samples take `t` at source time `s` into output frame `f` (slerp of local rotations).
void sample(const motion& m, double s, frames_buffer& out, std::size_t f) {
  const double x = std::clamp(s / m.frame_time_s, 0.0, static_cast<double>(m.num_frames - 1));
  const auto f0 = static_cast<std::size_t>(std::floor(x));
  const std::size_t f1 = std::min(m.num_frames - 1, f0 + 1);
  const double w = x - static_cast<double>(f0);
  const skeleton& sk = m.skeleton;
  const std::span<const double> a = m.frame(f0), b = m.frame(f1);
  for (std::size_t c = 0; c < out.num_channels; ++c) out.values[f * out.num_channels + c] = a[c] + w * (b[c] - a[c]);
  for (std::size_t p = 0; p < out.num_points; ++p) {
    if (sk.channel_count[p] == 0) {
      out.local(f, p) = Eigen::Quaterniond::Identity();
      continue;
    }
    out.local(f, p) = local_rotation(sk, a, p).slerp(w, local_rotation(sk, b, p));
  }
}

// The rotation channels of point p: their indices and axes.
struct rotation_layout {
  std::vector<std::uint32_t> channels;
  std::vector<int> axes;
  bool solvable = false;  // three distinct axes
};

std::vector<rotation_layout> rotation_layouts(const skeleton& s) {
  std::vector<rotation_layout> out(s.num_points());
  for (std::size_t p = 0; p < s.num_points(); ++p) {
    for (std::uint32_t c = s.channel_begin[p]; c < s.channel_begin[p] + s.channel_count[p]; ++c) {
      if (!is_rotation(s.channels[c])) continue;
      out[p].channels.push_back(c);
      out[p].axes.push_back(channel_axis(s.channels[c]));
    }
    const auto& ax = out[p].axes;
    out[p].solvable = ax.size() == 3 && ax[0] != ax[1] && ax[1] != ax[2] && ax[0] != ax[2];
  }
  return out;
}

// Writes the local rotations back as Euler channels, each frame referenced on the one before.
void write_rotations(frames_buffer& b, const std::vector<rotation_layout>& layouts) {
  for (std::size_t f = 0; f < b.num_frames; ++f) {
    for (std::size_t p = 0; p < b.num_points; ++p) {
      const rotation_layout& l = layouts[p];
      if (!l.solvable) continue;
      std::array<double, 3> ref{};
      const std::size_t rf = f > 0 ? f - 1 : f;
      for (std::size_t k = 0; k < 3; ++k) ref[k] = b.values[rf * b.num_channels + l.channels[k]];
      const std::array<double, 3> e =
          euler_from_matrix(b.local(f, p).toRotationMatrix(), l.axes[0], l.axes[1], l.axes[2], ref);
      for (std::size_t k = 0; k < 3; ++k) b.values[f * b.num_channels + l.channels[k]] = e[k];
    }
  }
}

// Root position channels (per axis, -1 when absent) of point 0.
std::array<int, 3> root_position_channels(const skeleton& s) {
  std::array<int, 3> out{-1, -1, -1};
  for (std::uint32_t c = s.channel_begin[0]; c < s.channel_begin[0] + s.channel_count[0]; ++c)
    if (!is_rotation(s.channels[c])) out[static_cast<std::size_t>(channel_axis(s.channels[c]))] = static_cast<int>(c);
  return out;
}

Eigen::Vector3d root_world(const frames_buffer& b, std::size_t f, const skeleton& s, const std::array<int, 3>& pc) {
  Eigen::Vector3d v(s.offsets[0][0], s.offsets[0][1], s.offsets[0][2]);
  for (int k = 0; k < 3; ++k)
    if (pc[static_cast<std::size_t>(k)] >= 0) v[k] += b.values[f * b.num_channels + static_cast<std::size_t>(pc[static_cast<std::size_t>(k)])];
  return v;
}

void set_root_world(frames_buffer& b, std::size_t f, const skeleton& s, const std::array<int, 3>& pc, const Eigen::Vector3d& v) {
  for (int k = 0; k < 3; ++k)
    if (pc[static_cast<std::size_t>(k)] >= 0)
      b.values[f * b.num_channels + static_cast<std::size_t>(pc[static_cast<std::size_t>(k)])] = v[k] - s.offsets[0][static_cast<std::size_t>(k)];
}

std::vector<double> target_counts(const compose_options& o) {
  std::vector<double> t(o.counts + 1);
  for (std::size_t k = 0; k <= o.counts; ++k) t[k] = o.start_s + static_cast<double>(k) * 60.0 / o.bpm;
  return t;
}

// A join of the rendered dance: its frame and the previous unit's first frame.
struct join_frames {
  std::size_t frame = 0;
  std::int64_t previous_start = 0;
};

// Frames on each side of a transition whose least-squares quadratic gives the velocity and
// acceleration at its ends.
constexpr std::size_t k_fit_frames = 4;

// Rate and acceleration (per frame, per frame^2) at sample 0 of y[0..k_fit_frames] (y[u] taken u
// frames away from the transition, y[0] at its end): the least-squares quadratic through y[0].
std::array<double, 2> end_derivatives(const std::array<double, k_fit_frames + 1>& y) {
  double s1 = 0.0, s2 = 0.0, u2 = 0.0, u3 = 0.0, u4 = 0.0;
  for (std::size_t u = 1; u <= k_fit_frames; ++u) {
    const double x = static_cast<double>(u), d = y[u] - y[0];
    s1 += x * d;
    s2 += x * x * d;
    u2 += x * x;
    u3 += x * x * x;
    u4 += x * x * x * x;
  }
  const double det = u2 * u4 - u3 * u3;
  return {(u4 * s1 - u3 * s2) / det, 2.0 * (u2 * s2 - u3 * s1) / det};
}

// The quintic Hermite curve from value p0, rate v0 and acceleration a0 at s = 0 to p1, v1, a1 at
// s = 1 (rates per unit of s): the minimum-jerk curve between the two states (Flash and Hogan 1985).
double quintic_hermite(double s, double p0, double v0, double a0, double p1, double v1, double a1) {
  const double s2 = s * s, s3 = s2 * s, s4 = s3 * s, s5 = s4 * s;
  return p0 * (1 - 10 * s3 + 15 * s4 - 6 * s5) + v0 * (s - 6 * s3 + 8 * s4 - 3 * s5) +
         a0 * 0.5 * (s2 - 3 * s3 + 3 * s4 - s5) + p1 * (10 * s3 - 15 * s4 + 6 * s5) +
         v1 * (-4 * s3 + 7 * s4 - 3 * s5) + a1 * 0.5 * (s3 - 2 * s4 + s5);
}

// Replaces frames from+1 .. to-1 of `b` by a minimum-jerk transition from the motion up to frame
// `from` to the motion from frame `to` on, through the join at frame `join`: every channel that is
// not a rotation, and every local rotation (as a rotation vector about the two ends' mean),
// follows two quintics (from..join, join..to) that meet value, velocity and acceleration at both
// ends, so the dance is C2 through the join. At the join the state is `via` times the units' own
// there (the mean of the outgoing unit's, extrapolated, and the incoming unit's: the pose and
// speed they hit the count with) plus 1 - `via` times that of the single quintic from `from` to
// `to` (via 0 is that quintic, the smoothest). Needs k_fit_frames frames before `from` and after
// `to`.
void transition(frames_buffer& b, const skeleton& sk, std::size_t from, std::size_t join, std::size_t to,
                double via) {
  if (join < from + 2 || to < join + 2) via = 0.0;
  const auto fill = [&](const auto& value_at, const auto& store) {
    std::array<double, k_fit_frames + 1> ya{}, yb{};
    for (std::size_t u = 0; u <= k_fit_frames; ++u) {
      ya[u] = value_at(from - u);
      yb[u] = value_at(to + u);
    }
    const std::array<double, 2> da = end_derivatives(ya), db = end_derivatives(yb);
    const double span = static_cast<double>(to - from);  // frames
    // The single quintic, s = frames from `from` / span; its value and frame rates at frame x.
    const auto single = [&](double x) {
      return quintic_hermite(x / span, ya[0], -da[0] * span, da[1] * span * span, yb[0], db[0] * span,
                             db[1] * span * span);
    };
    std::vector<double> vals(to - from + 1);
    if (via <= 0.0) {
      for (std::size_t f = from + 1; f < to; ++f) vals[f - from] = single(static_cast<double>(f - from));
    } else {
      std::array<double, k_fit_frames + 1> ja{}, jb{};
      for (std::size_t u = 0; u <= k_fit_frames; ++u) {
        ja[u] = value_at(join - 1 - u);
        jb[u] = value_at(join + u);
      }
      const std::array<double, 2> dja = end_derivatives(ja), djb = end_derivatives(jb);
      const double xj = static_cast<double>(join - from), h = 0.5;
      const double s0 = single(xj), sp = single(xj + h), sm = single(xj - h);
      const double xm = via * 0.5 * (ja[0] - dja[0] + 0.5 * dja[1] + jb[0]) + (1.0 - via) * s0;
      const double vm = via * 0.5 * (-dja[0] + dja[1] + djb[0]) + (1.0 - via) * (sp - sm) / (2.0 * h);
      const double am = via * 0.5 * (dja[1] + djb[1]) + (1.0 - via) * (sp - 2.0 * s0 + sm) / (h * h);
      const double s1 = xj, s2 = static_cast<double>(to - join);
      for (std::size_t f = from + 1; f < to; ++f) {
        if (f <= join) {
          const double s = static_cast<double>(f - from) / s1;
          vals[f - from] = quintic_hermite(s, ya[0], -da[0] * s1, da[1] * s1 * s1, xm, vm * s1, am * s1 * s1);
        } else {
          const double s = static_cast<double>(f - join) / s2;
          vals[f - from] = quintic_hermite(s, xm, vm * s2, am * s2 * s2, yb[0], db[0] * s2, db[1] * s2 * s2);
        }
      }
    }
    for (std::size_t f = from + 1; f < to; ++f) store(f, vals[f - from]);
  };
  for (std::size_t c = 0; c < b.num_channels; ++c) {
    if (is_rotation(sk.channels[c])) continue;
    fill([&](std::size_t f) { return b.values[f * b.num_channels + c]; },
         [&](std::size_t f, double v) { b.values[f * b.num_channels + c] = v; });
  }
  for (std::size_t p = 0; p < b.num_points; ++p) {
    if (sk.channel_count[p] == 0) continue;
    const Eigen::Quaterniond mid = b.local(from, p).slerp(0.5, b.local(to, p)).normalized();
    const Eigen::Quaterniond inv = mid.conjugate();
    std::vector<Eigen::Vector3d> out(to - from + 1, Eigen::Vector3d::Zero());
    for (int k = 0; k < 3; ++k) {
      fill([&](std::size_t f) { return rotation_vector(inv * b.local(f, p))[k]; },
           [&](std::size_t f, double v) { out[f - from][k] = v; });
    }
    for (std::size_t f = from + 1; f < to; ++f) b.local(f, p) = mid * from_rotation_vector(out[f - from]);
  }
}

// The world rotation of point p in frame f of `b` (the product of the local rotations above it).
Eigen::Quaterniond world_rotation(frames_buffer& b, const skeleton& sk, std::size_t f, std::size_t p) {
  Eigen::Quaterniond q = b.local(f, p);
  for (int a = sk.parents[p]; a >= 0; a = sk.parents[static_cast<std::size_t>(a)])
    q = b.local(f, static_cast<std::size_t>(a)) * q;
  return q;
}

// Two-bone IK (Holden, "Simple Two Joint IK", 2017): turns the local rotations of `hip` and `knee`
// so that `ankle` reaches `target`, the knee staying in the leg's plane, and sets the ankle's
// local rotation so its world rotation is unchanged (the toe keeps its place relative to the
// ankle). `pos`, `rot` are the frame's world positions and rotations before the change.
void two_bone_ik(frames_buffer& b, const skeleton& sk, std::size_t f, std::size_t hip, std::size_t knee,
                 std::size_t ankle, const Eigen::Vector3d& target, std::span<const Eigen::Vector3d> pos,
                 std::span<const Eigen::Quaterniond> rot) {
  const Eigen::Vector3d a = pos[hip], bk = pos[knee], c = pos[ankle];
  const double lab = (bk - a).norm(), lcb = (bk - c).norm();
  if (lab < 1e-9 || lcb < 1e-9) return;
  const double eps = 1e-4 * (lab + lcb);
  const double lat = std::clamp((target - a).norm(), std::fabs(lab - lcb) + eps, lab + lcb - eps);
  const auto angle = [](const Eigen::Vector3d& u, const Eigen::Vector3d& v) {
    return std::acos(std::clamp(u.normalized().dot(v.normalized()), -1.0, 1.0));
  };
  const double ac_ab_0 = angle(c - a, bk - a), ba_bc_0 = angle(a - bk, c - bk),
               ac_at_0 = angle(c - a, target - a);
  const double ac_ab_1 =
      std::acos(std::clamp((lcb * lcb - lab * lab - lat * lat) / (-2.0 * lab * lat), -1.0, 1.0));
  const double ba_bc_1 =
      std::acos(std::clamp((lat * lat - lab * lab - lcb * lcb) / (-2.0 * lab * lcb), -1.0, 1.0));
  Eigen::Vector3d axis0 = (c - a).cross(bk - a), axis1 = (c - a).cross(target - a);
  if (axis0.norm() < 1e-12) return;  // a straight leg: no bend plane
  axis0.normalize();
  const Eigen::Quaterniond& hip_world = rot[hip];
  const Eigen::Quaterniond& knee_world = rot[knee];
  Eigen::Quaterniond r_hip(Eigen::AngleAxisd(ac_ab_1 - ac_ab_0, hip_world.conjugate() * axis0));
  if (axis1.norm() > 1e-12)
    r_hip =
        r_hip * Eigen::Quaterniond(Eigen::AngleAxisd(ac_at_0, hip_world.conjugate() * axis1.normalized()));
  const Eigen::Quaterniond r_knee(Eigen::AngleAxisd(ba_bc_1 - ba_bc_0, knee_world.conjugate() * axis0));
  const Eigen::Quaterniond ankle_world = rot[ankle];
  b.local(f, hip) = (b.local(f, hip) * r_hip).normalized();
  b.local(f, knee) = (b.local(f, knee) * r_knee).normalized();
  const int parent = sk.parents[ankle];
  if (parent >= 0)
    b.local(f, ankle) =
        (world_rotation(b, sk, f, static_cast<std::size_t>(parent)).conjugate() * ankle_world).normalized();
}

// A toe that lands only at the end of a transition is drawn onto its place over this share of the
// transition, then held (docs/compose.md: 0.5 gave the toe slide of the sources on the tuning
// library, 1.0 slid 50 % more).
constexpr double k_landing_share = 0.5;

// The share of the units' own state at the join a transition passes through, tried in this order
// (compose.h, step 4): the units' own pose and speed on the count where that is smooth enough,
// else halfway, else the single minimum-jerk quintic.
constexpr std::array<double, 3> k_via_levels = {1.0, 0.5, 0.0};

// Where the output's toes are planted: per side and frame, the weight of the lock (1 planted, 0
// free) and the frame whose toe position anchors a lock that starts there.
struct foot_plan {
  std::vector<std::uint8_t> planted[2];  // the units' own: per side and output frame, 1 while planted
  std::vector<double> own_speed[2];      // the units' own toe speed on the floor there, leg/s of their take
  std::vector<double> weight[2];
  std::vector<std::size_t> anchor_frame[2];
  std::vector<double> rate;  // source seconds per output second there (above 1: the unit sped up)
  explicit foot_plan(std::size_t frames) {
    rate.assign(frames, 1.0);
    for (int side = 0; side < 2; ++side) {
      planted[side].assign(frames, 0);
      own_speed[side].assign(frames, 0.0);
      weight[side].assign(frames, 0.0);
      anchor_frame[side].resize(frames);
      for (std::size_t f = 0; f < frames; ++f) anchor_frame[side][f] = f;
    }
  }
  // Through a transition from frame `from` to `to` (the units' own planted state taken at both
  // ends): a toe planted at `from` is held where it is there through the transition; one that
  // lands only at `to` is drawn onto its place there over `land_share` of the transition (in the
  // air: its frames stay unplanted, and the contact-edge hold, hold_contact_edges, holds it from
  // where the dance's contact rules see it land; counted as planted, it was dragged along the
  // floor, docs/compose.md "Feet through the transitions"). After the transition, a held toe
  // stays held for as long as its unit keeps it planted and still (its own toe slower than
  // `hold_speed`, leg lengths per second of its take), then is handed back to its unit over
  // `release_frames`: in the air when the unit lifts it, on the floor only when the unit's toe
  // slides or pivots (the dancer's own slides stay).
  void through_transition(std::size_t from, std::size_t to, double land_share, std::size_t release_frames,
                          double hold_speed) {
    for (int side = 0; side < 2; ++side) {
      std::vector<double>& w = weight[side];
      const bool at_from = planted[side][from] != 0, at_to = planted[side][to] != 0;
      if (at_from) w[from] = 1.0;
      for (std::size_t f = from + 1; f < to; ++f) {
        planted[side][f] = at_from ? 1 : 0;
        if (at_from) {
          w[f] = 1.0;
        } else if (at_to) {
          w[f] = smootherstep(static_cast<double>(f - from) / (land_share * static_cast<double>(to - from)));
          anchor_frame[side][f] = to;
        } else {
          w[f] = 0.0;
        }
      }
      if (!(at_from || at_to)) continue;
      if (!at_from) anchor_frame[side][to] = to;
      std::size_t f0 = to;
      for (; f0 < w.size() && planted[side][f0] && own_speed[side][f0] < hold_speed; ++f0) w[f0] = 1.0;
      for (std::size_t f = f0, k = 0; f < w.size() && planted[side][f] && k < release_frames; ++f, ++k)
        w[f] = 1.0 - smootherstep(static_cast<double>(k) /
                                  static_cast<double>(std::max<std::size_t>(1, release_frames)));
    }
  }
};

// Holds the toes where `plan_feet` locks them (weight 1: at the anchor; between 0 and 1: that
// share of the way from the toe's own place to the anchor; 0: free): the horizontal difference
// is taken up by the leg (two_bone_ik), and after a lock ends the difference is released over
// `release_frames` (a quintic smootherstep), so no foot jumps. A lock starting while another is
// being released carries it on.
// Each leg's hip, knee, ankle and toe (left, right).
constexpr role k_leg_chain[2][4] = {{role::left_hip, role::left_knee, role::left_ankle, role::left_toe},
                                    {role::right_hip, role::right_knee, role::right_ankle, role::right_toe}};

void move_toes(frames_buffer& b, const skeleton& sk, const body_roles& roles, const fk_plan& plan,
               const std::vector<Eigen::Vector3d>& offset);

// Whether both legs' hip, knee, ankle and toe are known (what the foot passes move).
bool has_legs(const body_roles& roles) {
  for (const auto& c : k_leg_chain)
    for (role r : c)
      if (roles[r] < 0) return false;
  return true;
}

// The world positions of both toes in every frame of `b`: toe[2 f + side] (0 left, 1 right).
std::vector<Eigen::Vector3d> toe_positions(const frames_buffer& b, const fk_plan& plan,
                                           const body_roles& roles) {
  std::vector<Eigen::Vector3d> pos(b.num_points);
  std::vector<Eigen::Quaterniond> rot(b.num_points);
  std::vector<Eigen::Vector3d> toe(b.num_frames * 2);
  for (std::size_t f = 0; f < b.num_frames; ++f) {
    plan.run(std::span<const double>(b.values.data() + f * b.num_channels, b.num_channels), pos, rot);
    for (int side = 0; side < 2; ++side)
      toe[2 * f + static_cast<std::size_t>(side)] =
          pos[static_cast<std::size_t>(roles[k_leg_chain[side][3]])];
  }
  return toe;
}

void lock_feet(frames_buffer& b, const skeleton& sk, const body_roles& roles, const foot_plan& plan_feet,
               std::size_t release_frames, int up) {
  if (!has_legs(roles)) return;
  const fk_plan plan(sk);
  const std::vector<Eigen::Vector3d> toe = toe_positions(b, plan, roles);
  std::vector<Eigen::Vector3d> offset(b.num_frames * 2, Eigen::Vector3d::Zero());
  for (int side = 0; side < 2; ++side) {
    const auto sd = static_cast<std::size_t>(side);
    Eigen::Vector3d anchor = Eigen::Vector3d::Zero(), released = Eigen::Vector3d::Zero();
    std::size_t since_lift = release_frames + 1;
    for (std::size_t f = 0; f < b.num_frames; ++f) {
      Eigen::Vector3d& off = offset[2 * f + sd];
      const Eigen::Vector3d here = on_floor(toe[2 * f + sd], up);
      const std::vector<double>& w = plan_feet.weight[side];
      if (w[f] > 0.0) {
        if (f == 0 || w[f - 1] <= 0.0) {
          const Eigen::Vector3d carried =
              since_lift < release_frames
                  ? Eigen::Vector3d(released * (1.0 - smootherstep(static_cast<double>(since_lift) /
                                                                   static_cast<double>(release_frames))))
                  : Eigen::Vector3d::Zero();
          anchor = on_floor(toe[2 * plan_feet.anchor_frame[side][f] + sd], up) + carried;
        }
        off = w[f] * (anchor - here);
        released = off;
        since_lift = 0;
      } else {
        ++since_lift;
        if (since_lift < release_frames)
          off = released *
                (1.0 - smootherstep(static_cast<double>(since_lift) / static_cast<double>(release_frames)));
      }
    }
  }
  move_toes(b, sk, roles, plan, offset);
}

// Toes of frames `f` moved by offset[2 f + side] (on the floor), the leg reaching them by
// two-bone IK (lock_feet's second half).
void move_toes(frames_buffer& b, const skeleton& sk, const body_roles& roles, const fk_plan& plan,
               const std::vector<Eigen::Vector3d>& offset) {
  std::vector<Eigen::Vector3d> pos(b.num_points);
  std::vector<Eigen::Quaterniond> rot(b.num_points);
  for (std::size_t f = 0; f < b.num_frames; ++f) {
    bool any = false;
    for (int side = 0; side < 2; ++side)
      any = any || offset[2 * f + static_cast<std::size_t>(side)].squaredNorm() > 1e-12;
    if (!any) continue;
    plan.run(std::span<const double>(b.values.data() + f * b.num_channels, b.num_channels), pos, rot);
    for (int side = 0; side < 2; ++side) {
      const Eigen::Vector3d& off = offset[2 * f + static_cast<std::size_t>(side)];
      if (off.squaredNorm() <= 1e-12) continue;
      const auto hip = static_cast<std::size_t>(roles[k_leg_chain[side][0]]);
      const auto knee = static_cast<std::size_t>(roles[k_leg_chain[side][1]]);
      const auto ankle = static_cast<std::size_t>(roles[k_leg_chain[side][2]]);
      two_bone_ik(b, sk, f, hip, knee, ankle, pos[ankle] + off, pos, rot);
    }
  }
}

// A unit played faster than its take slides its planted toes faster too (the dancer's own slides
// and pivots, and on captures the markers' jitter): where a toe is planted in its unit and free
// of every lock, it slides at most at its take's speed (its step on the floor from frame to
// frame divided by the retiming's speed-up, `foot_plan::rate`), the difference taken up by the
// leg, kept while the toe stays planted (free or locked), and handed back over `release_frames`
// after the contact, in the air (docs/compose.md,
// "Contact edges eased, slides at the take's speed, a rhythm tie-breaker").
void keep_slide_speed(frames_buffer& b, const skeleton& sk, const body_roles& roles, const foot_plan& feet,
                      std::size_t release_frames, int up) {
  if (!has_legs(roles)) return;
  const fk_plan plan(sk);
  const std::vector<Eigen::Vector3d> toe = toe_positions(b, plan, roles);
  std::vector<Eigen::Vector3d> offset(b.num_frames * 2, Eigen::Vector3d::Zero());
  bool any = false;
  for (int side = 0; side < 2; ++side) {
    const auto sd = static_cast<std::size_t>(side);
    Eigen::Vector3d released = Eigen::Vector3d::Zero();  // the offset where the last contact ended
    std::size_t since = release_frames;                  // frames since then
    for (std::size_t f = 1; f < b.num_frames; ++f) {
      Eigen::Vector3d& off = offset[2 * f + sd];
      const Eigen::Vector3d& before = offset[2 * (f - 1) + sd];
      const bool free_planted = feet.planted[side][f] && feet.weight[side][f] <= 0.0;
      const bool was = feet.planted[side][f - 1] && feet.weight[side][f - 1] <= 0.0;
      if (free_planted && was) {
        const Eigen::Vector3d step = on_floor(toe[2 * f + sd] - toe[2 * (f - 1) + sd], up);
        const double keep = 1.0 / std::max(1.0, feet.rate[f]);
        off = before + (keep - 1.0) * step;  // the toe's step on the floor at its take's speed
      } else if (feet.planted[side][f]) {
        // A contact starts, or a lock holds the toe (lock_feet ran before): whatever is being
        // handed back stays as it is (handed back under a lock, the held toe slid; review).
        off = before;
      } else {
        if (feet.planted[side][f - 1]) released = before, since = 0;
        ++since;
        off = since < release_frames
                  ? Eigen::Vector3d(released * (1.0 - smootherstep(static_cast<double>(since) /
                                                                   static_cast<double>(release_frames))))
                  : Eigen::Vector3d::Zero();
      }
      any = any || off.squaredNorm() > 1e-12;
    }
  }
  if (any) move_toes(b, sk, roles, plan, offset);
}

// The source seconds per count at each of a unit's counts `c` (increasing): the harmonic mean of
// the two intervals around it, the interval itself at the ends (Fritsch and Carlson 1980: the
// cubic through the counts with these slopes is monotone).
std::vector<double> count_rates(const std::vector<double>& c) {
  const std::size_t n = c.size() - 1;
  std::vector<double> d(n + 1);
  for (std::size_t k = 0; k <= n; ++k) {
    const double before = k > 0 ? c[k] - c[k - 1] : c[1] - c[0];
    const double after = k < n ? c[k + 1] - c[k] : before;
    d[k] = 2.0 * before * after / (before + after);
  }
  return d;
}

// The source time at fraction `phi` of count interval k of counts `c` with rates `d` (per count).
double retimed(const std::vector<double>& c, const std::vector<double>& d, std::size_t k, double phi) {
  const double p2 = phi * phi, p3 = p2 * phi;
  return (2 * p3 - 3 * p2 + 1) * c[k] + (p3 - 2 * p2 + phi) * d[k] + (-2 * p3 + 3 * p2) * c[k + 1] +
         (p3 - p2) * d[k + 1];
}

// The toes' contact state as the dance's own contact rules see `b` (features/foot_contact.h, as
// scored): left and right per frame, 1 while planted; nothing when the features fail.
std::optional<std::array<std::vector<std::uint8_t>, 2>> seen_contacts(frames_buffer& b, const skeleton& sk,
                                                                      const body_roles& roles, double dt,
                                                                      bool takeoff_on_lift) {
  motion m;
  m.skeleton = sk;
  m.frame_time_s = dt;
  m.num_frames = b.num_frames;
  m.values = std::move(b.values);  // lent for the features, and given back
  result<feature_set> f = extract_features(m, scored_feature_options(takeoff_on_lift), &roles);
  b.values = std::move(m.values);
  if (!f) return std::nullopt;
  return std::array<std::vector<std::uint8_t>, 2>{std::move(f->left_foot.contact),
                                                  std::move(f->right_foot.contact)};
}

// Where the dance's own contact rules (features/foot_contact.h, as scored) find a toe planted
// that its unit had in the air (retimed slower, a lift or a landing is slower than the dancer's,
// and the rules hold the toe down while it already moves), the toe is held where the contact
// has it planted (its unit's own planted frame next to those frames), by the foot lock.
void hold_contact_edges(frames_buffer& b, const skeleton& sk, const body_roles& roles,
                        const foot_plan& units_feet, std::size_t release_frames, int up, double dt,
                        bool takeoff_on_lift, const std::vector<rotation_layout>& layouts) {
  const auto seen_both = seen_contacts(b, sk, roles, dt, takeoff_on_lift);
  if (!seen_both) return;
  foot_plan hold(b.num_frames);
  bool any = false;
  for (int side = 0; side < 2; ++side) {
    const std::vector<std::uint8_t>& seen = (*seen_both)[static_cast<std::size_t>(side)];
    const std::vector<std::uint8_t>& own = units_feet.planted[side];
    const std::size_t n = std::min(seen.size(), own.size());
    for (std::size_t lo = 0; lo < n;) {
      if (!seen[lo]) {
        ++lo;
        continue;
      }
      std::size_t hi = lo;
      while (hi < n && seen[hi]) ++hi;  // a contact: lo..hi-1
      std::size_t first_own = hi, last_own = hi;
      for (std::size_t k = lo; k < hi; ++k)
        if (own[k]) {
          if (first_own == hi) first_own = k;
          last_own = k;
        }
      if (first_own < hi) {
        if (first_own > lo) {
          // Drawn onto that place while still in the air, over the release frames before the
          // contact (after the toe's previous contact).
          std::size_t start = lo;
          while (start > 0 && lo - start < release_frames && !seen[start - 1]) --start;
          // A frame free of any hold before the draw, or the lock keeps the previous contact's
          // anchor (it re-anchors only after a zero weight).
          if (start < lo && start > 0 && hold.weight[side][start - 1] > 0.0) ++start;
          for (std::size_t k = start; k < lo; ++k) {
            hold.weight[side][k] =
                smootherstep(static_cast<double>(k - start + 1) / static_cast<double>(lo - start + 1));
            hold.anchor_frame[side][k] = first_own;
          }
        }
        for (std::size_t k = lo; k < first_own; ++k) {
          hold.weight[side][k] = 1.0;
          hold.anchor_frame[side][k] = first_own;
          any = true;
        }
        for (std::size_t k = last_own + 1; k < hi; ++k) {
          hold.weight[side][k] = 1.0;
          hold.anchor_frame[side][k] = last_own;
          any = true;
        }
      }
      lo = hi;
    }
  }
  if (!any) return;
  lock_feet(b, sk, roles, hold, release_frames, up);
  write_rotations(b, layouts);
}

// The toe's travel eased into and out of every contact the dance's own contact rules see: over
// up to `ease_frames` in the air before a landing the toe is drawn onto its place there (its
// horizontal speed falling to 0 as it arrives), and after a lift it leaves from where it was
// (its horizontal speed rising from 0), each the share smootherstep of the way between its own
// path and the contact's place, the leg reaching it by two-bone IK. The contact's first and last
// frames then no longer carry the toe's travel in the air next to them (the toe slide's central
// differences), which is where the slide of the composed dances is (docs/compose.md).
void ease_contact_edges(frames_buffer& b, const skeleton& sk, const body_roles& roles,
                        std::size_t ease_frames, int up, double dt, bool takeoff_on_lift,
                        const std::vector<rotation_layout>& layouts) {
  if (ease_frames == 0) return;
  const auto seen_both = seen_contacts(b, sk, roles, dt, takeoff_on_lift);
  if (!seen_both) return;
  foot_plan ease(b.num_frames);
  bool any = false;
  for (int side = 0; side < 2; ++side) {
    const std::vector<std::uint8_t>& seen = (*seen_both)[static_cast<std::size_t>(side)];
    const std::size_t n = std::min(seen.size(), b.num_frames);
    // The contacts, lo..hi-1 each.
    std::vector<std::pair<std::size_t, std::size_t>> contacts;
    for (std::size_t lo = 0; lo < n;) {
      if (!seen[lo]) {
        ++lo;
        continue;
      }
      std::size_t hi = lo;
      while (hi < n && seen[hi]) ++hi;
      contacts.emplace_back(lo, hi);
      lo = hi;
    }
    std::vector<double>& w = ease.weight[side];
    for (std::size_t c = 0; c < contacts.size(); ++c) {
      const auto [lo, hi] = contacts[c];
      // The air before it (after the previous contact) and after it (before the next), each
      // shared with the neighbouring contact's ease, a free frame between them (the foot lock
      // anchors a run of weights where it starts).
      const std::size_t air_before = c > 0 ? lo - contacts[c - 1].second : lo;
      const std::size_t air_after = c + 1 < contacts.size() ? contacts[c + 1].first - hi : n - hi;
      const std::size_t in = std::min(ease_frames, c > 0 ? (air_before - 1) / 2 : air_before);
      const std::size_t out =
          std::min(ease_frames, c + 1 < contacts.size() ? (air_after - 1) / 2 : air_after);
      for (std::size_t k = 0; k < in; ++k) {
        const std::size_t fr = lo - in + k;
        w[fr] = smootherstep(static_cast<double>(k + 1) / static_cast<double>(in + 1));
        ease.anchor_frame[side][fr] = lo;
        any = true;
      }
      for (std::size_t k = 0; k < out; ++k) {
        const std::size_t fr = hi + k;
        w[fr] = 1.0 - smootherstep(static_cast<double>(k + 1) / static_cast<double>(out + 1));
        ease.anchor_frame[side][fr] = hi - 1;
        any = true;
      }
    }
  }
  if (!any) return;
  lock_feet(b, sk, roles, ease, 0, up);
  write_rotations(b, layouts);
}

// A count interval from source s0 to s1 slowed down to `target_s` seconds (target_s > s1 - s0),
// when the frames where a toe is off the floor (not both planted, in the take's own contact
// state) take `swing_share` of the others' slow-down: the slow-down goes into the stance, and the
// steps keep more of their own speed. Sampled at 32 points of the interval, linear between them;
// built once per interval, `at` gives the source time at fraction phi of it.
class stance_slowed {
 public:
  stance_slowed(double s0, double s1, double target_s, const take_analysis& a, double frame_s,
                double swing_share)
      : s0_(s0), span_(s1 - s0) {
    const double ratio = target_s / span_;
    const std::size_t last = a.planted[0].size() - 1;
    std::array<double, m + 1> weight{};
    for (std::size_t j = 0; j <= m; ++j) {
      const auto fr = static_cast<std::size_t>(
          std::clamp<std::int64_t>(std::llround((s0 + span_ * static_cast<double>(j) / m) / frame_s), 0,
                                   static_cast<std::int64_t>(last)));
      weight[j] = a.planted[0][fr] && a.planted[1][fr] ? 1.0 : swing_share;
    }
    double mean = 0.0;
    for (std::size_t j = 0; j < m; ++j) mean += 0.5 * (weight[j] + weight[j + 1]) / m;
    // No stance to take the slow-down (share 0 over an interval without both toes down): alike.
    alike_ = !(mean > 0.0);
    if (alike_) return;
    // Target time per unit of source time at each sample, its mean `ratio`.
    for (std::size_t j = 1; j <= m; ++j) {
      const double r0 = 1.0 + (ratio - 1.0) * weight[j - 1] / mean,
                   r1 = 1.0 + (ratio - 1.0) * weight[j] / mean;
      cum_[j] = cum_[j - 1] + 0.5 * (r0 + r1) / m;
    }
  }
  double at(double phi) const {
    if (alike_) return s0_ + phi * span_;
    const double want = phi * cum_[m];
    std::size_t j = 0;
    while (j + 1 < m && cum_[j + 1] < want) ++j;
    const double x = (static_cast<double>(j) +
                      (cum_[j + 1] > cum_[j] ? (want - cum_[j]) / (cum_[j + 1] - cum_[j]) : 0.0)) /
                     m;
    return s0_ + std::clamp(x, 0.0, 1.0) * span_;
  }

 private:
  static constexpr std::size_t m = 32;
  double s0_ = 0.0, span_ = 0.0;
  bool alike_ = true;
  std::array<double, m + 1> cum_{};
};

// Renders a unit sequence (compose.h, steps 3 and 4).
composed_dance render(std::span<const compose_take> takes, const prepared& p, const std::vector<std::size_t>& seq,
                      const std::vector<double>& joins, double total, const compose_options& o) {
  const motion& first = takes[0].dance;
  const skeleton& sk = first.skeleton;
  const double fps = o.fps > 0.0 ? o.fps : first.fps();
  const double dt = 1.0 / fps;
  const int up = p.up;
  const double beat = 60.0 / o.bpm;
  composed_dance out;
  out.options = o;
  out.notes = p.notes;
  out.total_cost = total;
  out.count_times_s = target_counts(o);
  const auto end_frame = static_cast<std::size_t>(frame_at(out.count_times_s.back() + 0.5 * beat, dt, rounding::nearest));
  frames_buffer b;
  b.num_frames = end_frame + 1;
  b.num_points = sk.num_points();
  b.num_channels = sk.num_channels();
  b.locals.resize(b.num_frames * b.num_points);
  b.values.resize(b.num_frames * b.num_channels);
  const std::array<int, 3> pc = root_position_channels(sk);
  const std::vector<rotation_layout> layouts = rotation_layouts(sk);
  const std::size_t blend_frames = static_cast<std::size_t>(std::llround(o.blend_beats * beat / dt));

  Eigen::Vector3d end_facing = unit_axis(up == 2 ? 1 : 2);
  Eigen::Vector3d end_anchor[3] = {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};  // left toe, right toe, hips
  std::size_t count = 0;
  std::vector<join_frames> joins_at;  // every join, in order
  foot_plan feet(b.num_frames);
  const auto release_frames = static_cast<std::size_t>(std::llround(o.foot_release_beats * beat / dt));
  for (std::size_t i = 0; i < seq.size(); ++i) {
    const unit_info& u = p.units[seq[i]];
    const compose_take& take = *p.sources[u.source];
    const take_analysis& a = p.takes[u.source];
    compose_slot slot = slot_of(u, count);
    slot.join_cost = i < joins.size() && i > 0 ? joins[i] : 0.0;
    if (count / k_phrase < o.repeat_of.size()) slot.repeats_phrase = o.repeat_of[count / k_phrase];
    const std::size_t f_begin = i == 0 ? 0 : static_cast<std::size_t>(frame_at(out.count_times_s[count], dt, rounding::nearest));
    const std::size_t f_end = i + 1 == seq.size()
                                  ? b.num_frames
                                  : static_cast<std::size_t>(frame_at(out.count_times_s[count + u.num_counts], dt, rounding::nearest));
    slot.target_first_frame = static_cast<std::int64_t>(f_begin);
    slot.target_end_frame = static_cast<std::int64_t>(f_end);
    // Retime: count k of the unit (its grid's or its motion beat) onto target count k, between
    // them a monotone cubic (C1: the speed does not jump on the counts); with
    // swing_slowdown_share < 1 a slowed interval is stance_slowed's piecewise-linear map instead.
    const std::vector<double> rates = count_rates(u.count_s);
    std::vector<std::optional<stance_slowed>> stance(u.num_counts);  // built where first needed
    // The lead-in (beats before count 0): the earliest frame within lead_in_beats of the first
    // count, and at least a quarter beat before it, where both toes are planted in the unit's take,
    // so the held pose leaves the floor as the dancer did (a toe held in the air and then moved
    // reads as a sliding contact: +5-25 % toe slide on the synthetic libraries, and eased in from
    // its held pose +4-16 %). Without such a frame the first pose is held until count 0.
    double lead_in = 0.0;
    if (i == 0 && o.lead_in_beats > 0.0 && u.count_s[1] > u.count_s[0]) {
      const double rate = u.count_s[1] - u.count_s[0];  // source seconds per target beat
      const double fdt = take.dance.frame_time_s;
      for (double b0 = o.lead_in_beats; b0 >= 0.25 && lead_in == 0.0; b0 -= fdt / rate) {
        const double t0 = u.count_s[0] - b0 * rate;
        if (t0 < 0.0) continue;
        const auto sf = static_cast<std::size_t>(std::clamp<std::int64_t>(
            frame_at(t0, fdt, rounding::nearest), 0, static_cast<std::int64_t>(a.fk.num_frames - 1)));
        if (a.planted[0][sf] && a.planted[1][sf]) lead_in = b0;
      }
    }
    double prev_src_s = 0.0;
    for (std::size_t f = f_begin; f < f_end; ++f) {
      const double tau = static_cast<double>(f) * dt;
      // Before count 0 the first unit's own lead into its first count (lead_in beats of its
      // source at its first interval's rate, from a frame where both its toes are planted), and
      // before that its pose there held.
      const double lowest = i == 0 ? -lead_in : 0.0;
      const double rel =
          std::clamp((tau - out.count_times_s[count]) / beat, lowest, static_cast<double>(u.num_counts));
      const std::size_t k =
          std::min(u.num_counts - 1, static_cast<std::size_t>(std::floor(std::max(rel, 0.0))));
      const double phi = rel - static_cast<double>(k);
      double src_s = rel >= 0.0 ? retimed(u.count_s, rates, k, phi)
                                : std::max(0.0, u.count_s[0] + rel * (u.count_s[1] - u.count_s[0]));
      if (rel >= 0.0 && o.swing_slowdown_share < 1.0 && beat > u.count_s[k + 1] - u.count_s[k]) {
        if (!stance[k])
          stance[k].emplace(u.count_s[k], u.count_s[k + 1], beat, a, take.dance.frame_time_s,
                            o.swing_slowdown_share);
        src_s = stance[k]->at(phi);
      }
      sample(take.dance, src_s, b, f);
      if (f > f_begin) feet.rate[f] = (src_s - prev_src_s) / dt;
      prev_src_s = src_s;
      const auto sf = static_cast<std::size_t>(
          std::clamp<std::int64_t>(frame_at(src_s, take.dance.frame_time_s, rounding::nearest), 0,
                                   static_cast<std::int64_t>(a.fk.num_frames - 1)));
      for (int side = 0; side < 2; ++side) {
        feet.planted[side][f] = a.planted[side][sf];
        feet.own_speed[side][f] = a.toe_floor_speed[side][sf];
      }
    }
    // Align: turn and move on the floor so the unit continues where the last one ended.
    int planted_mask = 0;
    if (i > 0) {
      const unit_info& prev = p.units[seq[i - 1]];
      for (int side = 0; side < 2; ++side)
        if (prev.end_planted[side] && u.start_planted[side]) planted_mask |= 1 << side;
    }
    const Eigen::Vector3d f_src = facing_of(a, u.first_frame, up);
    const double yaw = yaw_between(f_src, end_facing, up);
    const Eigen::Matrix3d rot = Eigen::AngleAxisd(yaw, unit_axis(up)).toRotationMatrix();
    const Eigen::Quaterniond qrot(rot);
    Eigen::Vector3d src_anchor = Eigen::Vector3d::Zero(), dst_anchor = Eigen::Vector3d::Zero();
    const std::size_t toe_point[2] = {static_cast<std::size_t>(a.roles[role::left_toe]),
                                      static_cast<std::size_t>(a.roles[role::right_toe])};
    const std::size_t hips = static_cast<std::size_t>(a.roles[role::hips]);
    if (planted_mask != 0) {
      int nsides = 0;
      for (int side = 0; side < 2; ++side) {
        if (!(planted_mask & (1 << side))) continue;
        src_anchor += a.fk.position(u.first_frame, toe_point[side]);
        dst_anchor += end_anchor[side];
        ++nsides;
      }
      src_anchor /= nsides;
      dst_anchor /= nsides;
      slot.foot_lock = planted_mask == 3 ? "both" : planted_mask == 1 ? "left" : "right";
    } else {
      src_anchor = a.fk.position(u.first_frame, hips);
      dst_anchor = end_anchor[2];
    }
    src_anchor = on_floor(src_anchor, up);
    dst_anchor = on_floor(dst_anchor, up);
    for (std::size_t f = f_begin; f < f_end; ++f) {
      const Eigen::Vector3d w = root_world(b, f, sk, pc);
      Eigen::Vector3d moved = rot * (w - src_anchor) + dst_anchor;
      moved[up] = w[up];
      set_root_world(b, f, sk, pc, moved);
      b.local(f, 0) = qrot * b.local(f, 0);
    }
    // Where this unit ends, for the next join.
    end_facing = rot * facing_of(a, u.last_frame, up);
    for (int side = 0; side < 2; ++side) end_anchor[side] = rot * on_floor(a.fk.position(u.last_frame, toe_point[side]) - src_anchor, up) + dst_anchor;
    end_anchor[2] = rot * on_floor(a.fk.position(u.last_frame, hips) - src_anchor, up) + dst_anchor;
    if (i > 0) {
      joins_at.push_back({f_begin, out.slots.back().target_first_frame});
      out.join_times_s.push_back(out.count_times_s[count]);
    }
    out.slots.push_back(slot);
    count += u.num_counts;
  }
  // Transitions: around every join, the frames from half a transition before to half after are
  // replaced by the minimum-jerk curve between the outgoing and the incoming unit. Its length is
  // the shortest from blend_beats to blend_max_beats (in eighths of a beat) whose mean joint jerk,
  // with the toes held as the foot lock below will hold them, is at most seam_jerk_target times
  // the units' own: the lower of their jerk within a beat of it and their mean over the dance.
  const std::vector<std::size_t> joints = scored_joints(sk);
  const std::size_t beat_frames = static_cast<std::size_t>(std::llround(beat / dt));
  const std::size_t max_frames =
      std::max(blend_frames, static_cast<std::size_t>(std::llround(o.blend_max_beats * beat / dt)));
  const std::size_t step = std::max<std::size_t>(1, beat_frames / 8);
  const std::size_t accent_frames =
      o.accent_blend_max_beats > 0.0
          ? std::max(blend_frames,
                     static_cast<std::size_t>(std::llround(o.accent_blend_max_beats * beat / dt)))
          : max_frames;
  std::vector<std::pair<std::size_t, std::size_t>> windows;  // per join, its first and last kept frame
  // The units' own mean joint jerk over the dance: the frames from the first to the last count
  // beyond every join's longest transition (and the stencil's two frames), before any transition.
  // The seam ratio (quality/dance_quality.h) compares the joins with this mean, not with the
  // frames next to them, and the units can be rougher than their mean where they are cut: the
  // Bandai Namco take's own unit starts score 1.3 (docs/compose.md, "Seams on real takes").
  double dance_own = 0.0;
  {
    const std::size_t reach = std::max(max_frames, accent_frames) / 2 + 3;
    const std::size_t counted_from =
        std::max<std::size_t>(2, static_cast<std::size_t>(std::ceil(out.count_times_s.front() / dt)));
    const std::size_t counted_to =
        std::min(b.num_frames - 3, static_cast<std::size_t>(std::floor(out.count_times_s.back() / dt)));
    std::vector<std::uint8_t> near(b.num_frames, 0);
    for (const join_frames& jf : joins_at)
      for (std::size_t f = jf.frame > reach ? jf.frame - reach : 0;
           f <= std::min(b.num_frames - 1, jf.frame + reach); ++f)
        near[f] = 1;
    if (counted_to > counted_from) {
      const poses units = buffer_poses(b, sk, counted_from - 2, counted_to + 2);
      std::size_t n = 0;
      for (std::size_t f = counted_from; f <= counted_to; ++f)
        if (!near[f]) {
          dance_own += mean_joint_jerk(units, joints, f - counted_from + 2, fps);
          ++n;
        }
      if (n > 0) dance_own /= static_cast<double>(n);
    }
  }
  for (std::size_t k = 0; k < joins_at.size(); ++k) {
    const join_frames& jf = joins_at[k];
    const std::size_t next = k + 1 < joins_at.size() ? joins_at[k + 1].frame : b.num_frames;
    const std::size_t left_limit = std::max<std::size_t>(static_cast<std::size_t>(jf.previous_start),
                                                         windows.empty() ? 0 : windows.back().second);
    const auto window_of = [&](std::size_t length) {
      const std::size_t half_before = std::min(length / 2, (jf.frame - left_limit) / 2);
      const std::size_t half_after = std::min(length - length / 2, (next - jf.frame) * 2 / 5);
      return std::pair<std::size_t, std::size_t>(jf.frame - half_before, jf.frame + half_after);
    };
    const auto usable = [&](std::pair<std::size_t, std::size_t> w) {
      return w.second >= w.first + 2 && w.first >= k_fit_frames + 2 &&
             w.second + k_fit_frames + 2 < b.num_frames;
    };
    // A candidate's mean joint jerk over its frames as it will be danced: the toes planted
    // through it held by the foot lock (lock_feet, on a copy of its frames). Judged without the
    // lock, a transition on a real take could meet the target and then have its jerk tripled by
    // the leg's IK (docs/compose.md, "Seams on real takes").
    const auto held_jerk = [&](std::pair<std::size_t, std::size_t> w) {
      const std::size_t from = w.first - 2, to = w.second + 2;
      frames_buffer held = b.copy_frames(from, to);
      foot_plan held_feet(held.num_frames);
      for (int side = 0; side < 2; ++side) {
        const auto lo = static_cast<std::ptrdiff_t>(from), hi = static_cast<std::ptrdiff_t>(to + 1);
        std::copy(feet.planted[side].begin() + lo, feet.planted[side].begin() + hi,
                  held_feet.planted[side].begin());
        std::copy(feet.own_speed[side].begin() + lo, feet.own_speed[side].begin() + hi,
                  held_feet.own_speed[side].begin());
      }
      held_feet.through_transition(2, w.second - from, k_landing_share, release_frames,
                                   o.foot_hold_max_speed);
      write_rotations(held, layouts);
      lock_feet(held, sk, p.takes[0].roles, held_feet, release_frames, up);
      const poses after = buffer_poses(held, sk, 0, held.num_frames - 1);
      double jerk = 0.0;
      for (std::size_t f = 2; f + 2 < held.num_frames; ++f) jerk += mean_joint_jerk(after, joints, f, fps);
      return jerk / static_cast<double>(held.num_frames - 4);
    };
    std::pair<std::size_t, std::size_t> chosen = window_of(blend_frames);
    double chosen_via = 0.0;
    // The units' own jerk within a beat outside the longest transition (before the next one), or
    // their mean over the dance when that is lower.
    const std::pair<std::size_t, std::size_t> widest = window_of(std::max(max_frames, accent_frames));
    const std::size_t lo = std::max<std::size_t>(left_limit, 2);
    const std::size_t hi =
        std::min(b.num_frames - 3, next > max_frames / 2 + 3 ? next - max_frames / 2 - 3 : 0);
    const std::size_t region_lo = lo - 2, region_hi = std::min(b.num_frames - 1, hi + 2);
    if (usable(widest) && region_hi > region_lo + 4) {
      // World positions only for the frames the units' own jerk reads: a beat each side of the
      // widest transition (and the stencil's two frames beyond).
      const std::size_t own_lo = std::max(lo, widest.first > beat_frames ? widest.first - beat_frames : 0);
      const std::size_t own_hi = std::min(hi, widest.second + beat_frames);
      const std::size_t pose_lo = own_lo - 2;
      const std::size_t pose_hi = std::max(pose_lo, std::min(region_hi, std::max(widest.first, own_hi) + 2));
      const poses before = buffer_poses(b, sk, pose_lo, pose_hi);
      double own = 0.0;
      std::size_t n_own = 0;
      for (std::size_t f = own_lo; f + 3 <= widest.first && f <= hi; ++f, ++n_own)
        own += mean_joint_jerk(before, joints, f - pose_lo, fps);
      for (std::size_t f = widest.second + 3; f <= own_hi; ++f, ++n_own)
        own += mean_joint_jerk(before, joints, f - pose_lo, fps);
      if (n_own > 0) {
        own /= static_cast<double>(n_own);
        if (dance_own > 0.0) own = std::min(own, dance_own);
        const frames_buffer saved = b.copy_frames(widest.first, widest.second);
        double best_ratio = k_inf;
        bool met = false;
        for (double via : k_via_levels) {
          const std::size_t limit = via >= 1.0 ? accent_frames : max_frames;
          for (std::size_t length = blend_frames; length <= limit && !met; length += step) {
            const std::pair<std::size_t, std::size_t> w = window_of(length);
            if (!usable(w)) continue;
            transition(b, sk, w.first, jf.frame, w.second, via);
            const double jerk = held_jerk(w);
            b.restore_frames(saved, widest.first);
            const double ratio = own > 0.0 ? jerk / own : 0.0;
            if (ratio < best_ratio) {
              best_ratio = ratio;
              chosen = w;
              chosen_via = via;
            }
            met = ratio <= o.seam_jerk_target;
          }
          if (met) break;
        }
      }
    }
    windows.push_back(chosen);
    if (!usable(chosen)) continue;
    transition(b, sk, chosen.first, jf.frame, chosen.second, chosen_via);
    feet.through_transition(chosen.first, chosen.second, k_landing_share, release_frames,
                            o.foot_hold_max_speed);
  }
  write_rotations(b, layouts);

  // Foot lock: a toe planted across a transition stays where it was (foot_plan), the leg reaching
  // it by two-bone IK; the correction is handed back over `foot_release_beats`. Elsewhere the
  // feet do what the units' own do.
  lock_feet(b, sk, p.takes[0].roles, feet, release_frames, up);
  write_rotations(b, layouts);
  if (o.keep_slide_speed) {
    keep_slide_speed(b, sk, p.takes[0].roles, feet, release_frames, up);
    write_rotations(b, layouts);
  }
  if (o.hold_contact_edges)
    hold_contact_edges(b, sk, p.takes[0].roles, feet, release_frames, up, dt, o.takeoff_on_lift, layouts);
  ease_contact_edges(b, sk, p.takes[0].roles,
                     static_cast<std::size_t>(std::llround(o.contact_ease_beats * beat / dt)), up, dt,
                     o.takeoff_on_lift, layouts);

  out.dance.skeleton = sk;
  out.dance.frame_time_s = dt;
  out.dance.num_frames = b.num_frames;
  out.dance.values = std::move(b.values);
  out.dance.source = "compose:seed=" + std::to_string(o.seed);
  return out;
}

}  // namespace

std::size_t compose_unit_id(std::size_t take, std::size_t segment) { return (take << 20) | segment; }

status compose_options::validate() const {
  const auto range = [](const char* name, double v, double lo, double hi) -> status {
    if (std::isfinite(v) && v >= lo && v <= hi) return ok_status();
    return value_error(std::string(name) + " must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], found " +
                       (std::isnan(v) ? std::string("nan") : std::to_string(v)));
  };
  for (const status& s :
       {range("bpm", bpm, 30.0, 300.0),
        range("start_s", start_s, 0.0, 60.0),
        range("variety", variety, 0.0, 1e6),
        range("continuation_cost", continuation_cost, 0.0, 1e6),
        range("same_movement_height", same_movement_height, 0.0, 1.0),
        closing_hold_s == 0.0 ? ok_status() : range("closing_hold_s", closing_hold_s, 1.0, 60.0),
        range("closing_hold_height", closing_hold_height, 0.0, 1.0),
        range("closing_hold_search_share", closing_hold_search_share, 0.0, 1.0),
        lead_in_beats == 0.0 ? ok_status() : range("lead_in_beats", lead_in_beats, 0.25, 8.0),
        range("jitter", jitter, 0.0, 1.0),
        range("blend_beats", blend_beats, 0.0, 2.0),
        range("foot_release_beats", foot_release_beats, 0.0, 2.0),
        range("contact_ease_beats", contact_ease_beats, 0.0, 2.0),
        range("foot_hold_max_speed", foot_hold_max_speed, 0.0, 1e3),
        range("blend_max_beats", blend_max_beats, 0.0, 2.0),
        range("accent_blend_max_beats", accent_blend_max_beats, 0.0, 2.0),
        range("seam_jerk_target", seam_jerk_target, 1e-3, 1e3),
        range("motion_beat_shift_beats", motion_beat_shift_beats, 0.0, 0.5),
        range("motion_beat_max_slowdown", motion_beat_max_slowdown, 0.0, 1.0),
        range("swing_slowdown_share", swing_slowdown_share, 0.0, 1.0),
        range("velocity_weight", velocity_weight, 0.0, 1e3)})
    if (!s) return s;
  if (status s = range("rhythm_weight", rhythm_weight, 0.0, 1e6); !s) return s;
  if (fps != 0.0) {
    if (status s = range("fps", fps, 1.0, 480.0); !s) return s;
  }
  if (counts < k_phrase || counts % k_phrase != 0 || counts > 100000 * k_phrase)
    return value_error("counts must be a multiple of 8 between 8 and 800000, found " + std::to_string(counts));
  if (beam < 1 || beam > 100000) return value_error("beam must be in [1, 100000], found " + std::to_string(beam));
  if (!repeat_of.empty()) {
    if (repeat_of.size() != counts / k_phrase)
      return value_error("repeat_of must hold one entry per phrase (" + std::to_string(counts / k_phrase) +
                         "), found " + std::to_string(repeat_of.size()));
    for (std::size_t k = 0; k < repeat_of.size(); ++k)
      if (repeat_of[k] < -1 || repeat_of[k] >= static_cast<int>(k))
        return value_error("repeat_of[" + std::to_string(k) + "] must be -1 or an earlier phrase, found " +
                           std::to_string(repeat_of[k]));
  }
  if (alternatives < 1 || alternatives > 100)
    return value_error("alternatives must be in [1, 100], found " + std::to_string(alternatives));
  return ok_status();
}

result<std::vector<composed_dance>> compose_dances(std::span<const compose_take> takes, const compose_options& o) {
  if (status s = o.validate(); !s) return std::move(s).take_error();
  result<prepared> p = prepare(takes, o);
  if (!p) return std::move(p).take_error();
  std::vector<std::vector<double>> joins;
  std::vector<double> totals;
  const std::vector<std::vector<std::size_t>> seqs = search(*p, o, joins, totals);
  if (seqs.empty())
    return make_error(error_code::missing,
                      "no sequence of the takes' units tiles the 8-count phrases (unit lengths available: see the plan)");
  std::vector<composed_dance> out;
  for (std::size_t i = 0; i < seqs.size(); ++i) out.push_back(render(takes, *p, seqs[i], joins[i], totals[i], o));
  return out;
}

result<composed_dance> compose_naive(std::span<const compose_take> takes, const compose_options& o) {
  if (status s = o.validate(); !s) return std::move(s).take_error();
  compose_options grid_only = o;  // no retiming: the units start on their grid's counts
  grid_only.motion_beat_shift_beats = 0.0;
  result<prepared> pr = prepare(takes, grid_only);
  if (!pr) return std::move(pr).take_error();
  const prepared& p = *pr;
  std::map<std::size_t, std::vector<std::size_t>> by_length;
  for (std::size_t u = 0; u < p.units.size(); ++u)
    if (!p.units[u].mirrored) by_length[p.units[u].num_counts].push_back(u);
  const motion& first = takes[0].dance;
  const double fps = o.fps > 0.0 ? o.fps : first.fps();
  const double dt = 1.0 / fps;
  composed_dance out;
  out.options = o;
  out.notes = p.notes;
  out.count_times_s = target_counts(o);
  const double beat = 60.0 / o.bpm;
  const auto end_frame = static_cast<std::size_t>(frame_at(out.count_times_s.back() + 0.5 * beat, dt, rounding::nearest));
  const std::size_t nc = first.skeleton.num_channels();
  out.dance.skeleton = first.skeleton;
  out.dance.frame_time_s = dt;
  out.dance.num_frames = end_frame + 1;
  out.dance.values.assign(out.dance.num_frames * nc, 0.0);
  out.dance.source = "compose-naive:seed=" + std::to_string(o.seed);
  std::size_t count = 0, draw = 0;
  while (count < o.counts) {
    const std::size_t room = k_phrase - count % k_phrase;
    std::vector<std::size_t> fits;
    for (const auto& [len, us] : by_length)
      if (len <= room) fits.insert(fits.end(), us.begin(), us.end());
    if (fits.empty()) return make_error(error_code::missing, "no unit fits the rest of a phrase");
    const std::size_t pick = fits[static_cast<std::size_t>(hash_unit(o.seed, draw++, 7) * static_cast<double>(fits.size()))];
    const unit_info& u = p.units[pick];
    const motion& src = p.sources[u.source]->dance;
    const std::size_t f_begin = count == 0 ? 0 : static_cast<std::size_t>(frame_at(out.count_times_s[count], dt, rounding::nearest));
    const std::size_t f_end = count + u.num_counts >= o.counts
                                  ? out.dance.num_frames
                                  : static_cast<std::size_t>(frame_at(out.count_times_s[count + u.num_counts], dt, rounding::nearest));
    compose_slot slot = slot_of(u, count);
    slot.target_first_frame = static_cast<std::int64_t>(f_begin);
    slot.target_end_frame = static_cast<std::int64_t>(f_end);
    for (std::size_t f = f_begin; f < f_end; ++f) {
      // Played at its own speed from its first frame (no retiming), held when it runs out.
      const double s = static_cast<double>(u.first_frame) * src.frame_time_s + static_cast<double>(f - f_begin) * dt;
      const std::size_t sf = std::min(src.num_frames - 1, static_cast<std::size_t>(std::llround(s / src.frame_time_s)));
      std::copy_n(src.frame(sf).begin(), nc, out.dance.values.begin() + static_cast<std::ptrdiff_t>(f * nc));
    }
    if (count > 0) out.join_times_s.push_back(out.count_times_s[count]);
    out.slots.push_back(slot);
    count += u.num_counts;
  }
  return out;
}

std::string composed_plan_json(const composed_dance& d, std::span<const compose_take> takes, int indent) {
  nlohmann::ordered_json j;
  j["format"] = "dancecut-compose-plan";
  j["version"] = 1;
  const compose_options& o = d.options;
  j["parameters"] = {{"bpm", o.bpm},
                     {"counts", o.counts},
                     {"start_s", o.start_s},
                     {"fps", o.fps > 0.0 ? o.fps : d.dance.fps()},
                     {"seed", o.seed},
                     {"variety", o.variety},
                     {"same_movement_height", o.same_movement_height},
                     {"variety_both_sides", o.variety_both_sides},
                     {"closing_hold_s", o.closing_hold_s},
                     {"closing_hold_height", o.closing_hold_height},
                     {"closing_hold_search_share", o.closing_hold_search_share},
                     {"lead_in_beats", o.lead_in_beats},
                     {"jitter", o.jitter},
                     {"continuation_cost", o.continuation_cost},
                     {"rhythm_weight", o.rhythm_weight},
                     {"beam", o.beam},
                     {"blend_beats", o.blend_beats},
                     {"blend_max_beats", o.blend_max_beats},
                     {"accent_blend_max_beats", o.accent_blend_max_beats},
                     {"seam_jerk_target", o.seam_jerk_target},
                     {"motion_beat_shift_beats", o.motion_beat_shift_beats},
                     {"motion_beat_max_slowdown", o.motion_beat_max_slowdown},
                     {"swing_slowdown_share", o.swing_slowdown_share},
                     {"hold_contact_edges", o.hold_contact_edges},
                     {"takeoff_on_lift", o.takeoff_on_lift},
                     {"foot_release_beats", o.foot_release_beats},
                     {"contact_ease_beats", o.contact_ease_beats},
                     {"keep_slide_speed", o.keep_slide_speed},
                     {"foot_landing_share_of_blend", k_landing_share},
                     {"foot_hold_max_speed_leg_per_s", o.foot_hold_max_speed},
                     {"velocity_weight_s2", o.velocity_weight},
                     {"alternatives", o.alternatives},
                     {"exclude", o.exclude},
                     {"mirror", o.mirror},
                     {"repeat_of", o.repeat_of},
                     {"repeat_min_correlation", o.repeat_min_correlation}};
  j["frames"] = d.dance.num_frames;
  j["duration_s"] = d.dance.duration_s();
  j["total_cost"] = d.total_cost;
  double join_sum = 0.0;
  auto slots = nlohmann::ordered_json::array();
  for (const compose_slot& s : d.slots) {
    join_sum += s.join_cost;
    slots.push_back({{"unit", s.unit_id},
                     {"take", s.take < takes.size() ? takes[s.take].name : std::string()},
                     {"segment", s.segment},
                     {"source_first_count", s.source_first_count},
                     {"source_frames", {s.source_first_frame, s.source_end_frame}},
                     {"target_first_count", s.target_first_count},
                     {"counts", s.num_counts},
                     {"target_frames", {s.target_first_frame, s.target_end_frame}},
                     {"start_s", d.count_times_s[s.target_first_count]},
                     {"join_cost", s.join_cost},
                     {"mirrored", s.mirrored},
                     {"repeats_phrase", s.repeats_phrase},
                     {"foot_lock", s.foot_lock}});
    if (s.take < takes.size() && s.segment < takes[s.take].library_ids.size())
      slots.back()["library_segment"] = takes[s.take].library_ids[s.segment];
  }
  j["join_cost_sum"] = join_sum;
  j["slots"] = slots;
  j["join_times_s"] = d.join_times_s;
  j["count_times_s"] = d.count_times_s;
  j["notes"] = d.notes;
  return j.dump(indent);
}

}  // namespace dancecut
