// Unit descriptors (include/dancecut/library/descriptor.h, docs/formats/library-sqlite.md).
#include "dancecut/library/descriptor.h"

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>
#include <unordered_map>

#include "dancecut/skeleton/forward_kinematics.h"

namespace dancecut {

namespace {

Eigen::Vector3d axis_vector(axis a) {
  Eigen::Vector3d v = Eigen::Vector3d::Zero();
  v[static_cast<int>(a)] = 1.0;
  return v;
}

// The motion in the root frame, posed on demand: the descriptors need about 4 frames per count
// (the samples and the joins), so posing only those keeps the descriptor a small share of the
// analysis (one full forward-kinematics pass over a 120 fps take cost 11 % of `segment`).
class root_track {
 public:
  root_track(const motion& m, const body_roles& roles, const feature_set& f, std::vector<std::uint8_t> keep)
      : m_(m),
        f_(f),
        plan_(m.skeleton, keep, false),
        first_(f.first_frame),
        n_(m.num_frames - f.first_frame) {
    const auto P = [&](role r) { return static_cast<std::size_t>(roles[r]); };
    for (std::size_t j = 0; j < k_descriptor_points.size(); ++j) points_[j] = P(k_descriptor_points[j]);
    hips_point_ = P(role::hips);
    left_hip_ = P(role::left_hip);
    right_hip_ = P(role::right_hip);
    pos_.assign(m.skeleton.num_points(), Eigen::Vector3d::Zero());
    rot_.assign(m.skeleton.num_points(), Eigen::Quaterniond::Identity());
    up_ = axis_vector(f.body.up);
    ea_ = axis_vector(static_cast<axis>((static_cast<int>(f.body.up) + 1) % 3));
    eb_ = axis_vector(static_cast<axis>((static_cast<int>(f.body.up) + 2) % 3));
  }

  std::size_t first() const { return first_; }
  std::size_t size() const { return n_; }
  std::size_t index(std::int64_t frame) const {
    const std::int64_t i = frame - static_cast<std::int64_t>(first_);
    return static_cast<std::size_t>(std::clamp<std::int64_t>(i, 0, static_cast<std::int64_t>(n_) - 1));
  }
  struct entry {
    std::array<float, k_pose_floats> pose;  // the points in the root frame, leg lengths
    Eigen::Vector3d hips;                   // world, file units
    Eigen::Matrix3d basis;                  // rows: lateral, up, forward
    double heading_rad;                     // atan2 of forward in the level plane, (-pi, pi]
  };
  // Entry i (a motion frame first() + i), posed the first time it is asked for.
  const entry& at(std::size_t i) {
    auto it = cache_.find(i);
    if (it != cache_.end()) return it->second;
    entry e;
    plan_.run(m_.frame(first_ + i), pos_, rot_);
    Eigen::Vector3d l = pos_[left_hip_] - pos_[right_hip_];
    l -= l.dot(up_) * up_;
    const Eigen::Vector3d lateral =
        l.norm() > 1e-9 ? Eigen::Vector3d(l.normalized()) : Eigen::Vector3d(ea_.cross(up_));
    const Eigen::Vector3d forward = lateral.cross(up_);
    e.basis.row(0) = lateral;
    e.basis.row(1) = up_;
    e.basis.row(2) = forward;
    e.hips = pos_[hips_point_];
    const double inv_leg = 1.0 / f_.body.leg_length;
    for (std::size_t j = 0; j < k_descriptor_points.size(); ++j) {
      const Eigen::Vector3d local = e.basis * (pos_[points_[j]] - e.hips) * inv_leg;
      for (int c = 0; c < 3; ++c) e.pose[j * 3 + static_cast<std::size_t>(c)] = static_cast<float>(local[c]);
    }
    e.heading_rad = std::atan2(forward.dot(eb_), forward.dot(ea_));
    return cache_.emplace(i, e).first->second;
  }

 private:
  const motion& m_;
  const feature_set& f_;
  fk_plan plan_;
  std::size_t first_, n_;
  std::array<std::size_t, k_descriptor_points.size()> points_{};
  std::size_t hips_point_ = 0, left_hip_ = 0, right_hip_ = 0;
  std::vector<Eigen::Vector3d> pos_;
  std::vector<Eigen::Quaterniond> rot_;
  Eigen::Vector3d up_, ea_, eb_;
  std::unordered_map<std::size_t, entry> cache_;
};

result<std::unique_ptr<root_track>> track_root(const motion& m, const body_roles& roles,
                                               const feature_set& f) {
  for (role r : k_descriptor_points) {
    if (!roles.has(r))
      return make_error(error_code::missing,
                        "the descriptor needs the " + std::string(role_name(r)) + " joint");
  }
  if (!roles.has(role::hips) || !roles.has(role::left_hip) || !roles.has(role::right_hip))
    return make_error(error_code::missing, "the descriptor needs the hips and both hip joints");
  if (!(f.body.leg_length > 0.0))
    return make_error(error_code::value, "the leg length is 0: poses cannot be normalised");
  if (f.num_frames != m.num_frames || f.first_frame >= m.num_frames)
    return make_error(error_code::value, "the features do not belong to this motion (frame counts differ)");
  std::vector<std::size_t> wanted;
  for (role r : k_descriptor_points) wanted.push_back(static_cast<std::size_t>(roles[r]));
  for (role r : {role::hips, role::left_hip, role::right_hip})
    wanted.push_back(static_cast<std::size_t>(roles[r]));
  return std::make_unique<root_track>(m, roles, f, points_with_ancestors(m.skeleton, wanted));
}

// Count position of time t on the grid: k + the fraction of count k elapsed (extrapolated past the ends).
double count_position(const count_grid& g, double t) {
  const std::vector<double>& ts = g.times_s();
  auto it = std::upper_bound(ts.begin(), ts.end(), t);
  std::size_t k = it == ts.begin() ? 0 : static_cast<std::size_t>(it - ts.begin()) - 1;
  k = std::min(k, ts.size() - 2);
  return static_cast<double>(k) + (t - ts[k]) / (ts[k + 1] - ts[k]);
}

// The pose at time t_s, interpolated linearly between the two nearest frames; returns the
// earlier frame's entry index.
std::size_t sample_pose(root_track& t, double frame_time_s, double t_s, float* out) {
  double x = t_s / frame_time_s - static_cast<double>(t.first());
  x = std::clamp(x, 0.0, static_cast<double>(t.size() - 1));
  const std::size_t i0 = static_cast<std::size_t>(std::floor(x));
  const std::size_t i1 = std::min(i0 + 1, t.size() - 1);
  const float w = static_cast<float>(x - static_cast<double>(i0));
  const std::array<float, k_pose_floats> a = t.at(i0).pose;
  const std::array<float, k_pose_floats>& b = t.at(i1).pose;
  for (std::size_t c = 0; c < k_pose_floats; ++c) out[c] = a[c] + w * (b[c] - a[c]);
  return i0;
}

join_descriptor join_at(root_track& t, const feature_set& f, std::int64_t frame, double beat_s) {
  join_descriptor j;
  const std::size_t i = t.index(frame);
  const root_track::entry e = t.at(i);
  j.pose.assign(e.pose.begin(), e.pose.end());
  // Central difference over an eighth of a beat each side (at least one frame): short enough to
  // be the velocity at the cut, long enough to average out a frame of capture noise.
  const double dt = f.frame_time_s;
  const std::size_t h = std::max<std::size_t>(1, static_cast<std::size_t>(std::lround(beat_s / 8.0 / dt)));
  const std::size_t i0 = i >= h ? i - h : 0;
  const std::size_t i1 = std::min(i + h, t.size() - 1);
  j.velocity.assign(k_pose_floats, 0.0f);
  if (i1 > i0) {
    const root_track::entry e0 = t.at(i0);
    const root_track::entry& e1 = t.at(i1);
    const double scale = beat_s / (static_cast<double>(i1 - i0) * dt);
    for (std::size_t c = 0; c < k_pose_floats; ++c)
      j.velocity[c] = static_cast<float>(static_cast<double>(e1.pose[c] - e0.pose[c]) * scale);
    const Eigen::Vector3d v = e.basis * (e1.hips - e0.hips) * (scale / f.body.leg_length);
    for (int c = 0; c < 3; ++c) j.root_velocity[static_cast<std::size_t>(c)] = static_cast<float>(v[c]);
  }
  const Eigen::Vector3d up = axis_vector(f.body.up);
  j.root_height = static_cast<float>((e.hips.dot(up) - f.floor_height) / f.body.leg_length);
  const std::size_t fr = t.first() + i;
  j.left_planted = fr < f.left_foot.contact.size() && f.left_foot.contact[fr] != 0;
  j.right_planted = fr < f.right_foot.contact.size() && f.right_foot.contact[fr] != 0;
  return j;
}

unit_descriptor describe(root_track& t, const feature_set& f, const count_grid& g, std::size_t a,
                         std::size_t b) {
  unit_descriptor u;
  u.counts = static_cast<int>(b - a);
  const double beat_s = (g.time_s(b) - g.time_s(a)) / static_cast<double>(b - a);
  u.bpm = 60.0 / beat_s;
  const std::size_t ia = t.index(g.frame(a)), ib = t.index(g.frame(b));
  const std::size_t fa = t.first() + ia, fb = t.first() + ib;

  std::size_t sym = 0, frames = 0, effort_n = 0;
  double effort = 0.0;
  for (std::size_t fr = fa; fr < std::max(fb, fa + 1); ++fr) {
    ++frames;
    if (f.symmetric[fr] != 0) ++sym;
    const double e = f.weight_effort_smooth_rad_per_s[fr];
    if (std::isfinite(e)) {
      effort += e;
      ++effort_n;
    }
  }
  u.symmetric_share = static_cast<double>(sym) / static_cast<double>(frames);
  u.energy = effort_n > 0 ? effort / static_cast<double>(effort_n) : 0.0;

  // Landings on their nearest half count; one at the unit's end belongs to the next unit.
  u.left_feet.assign(static_cast<std::size_t>(2 * u.counts), '.');
  u.right_feet = u.left_feet;
  const auto mark = [&](const std::vector<std::size_t>& landings, std::string& pattern) {
    for (std::size_t fr : landings) {
      const double pos = count_position(g, static_cast<double>(fr) * f.frame_time_s);
      const long slot = std::lround(2.0 * pos) - 2 * static_cast<long>(a);
      if (slot >= 0 && slot < 2 * u.counts && pattern[static_cast<std::size_t>(slot)] != 'x') {
        pattern[static_cast<std::size_t>(slot)] = 'x';
        ++u.landings;
      }
    }
  };
  mark(f.left_foot.landings, u.left_feet);
  mark(f.right_foot.landings, u.right_feet);
  u.steps_per_count = static_cast<double>(u.landings) / static_cast<double>(u.counts);

  const Eigen::Vector3d up = axis_vector(f.body.up);
  Eigen::Vector3d d = t.at(ib).hips - t.at(ia).hips;
  d -= d.dot(up) * up;
  const double height = f.body.height > 0.0 ? f.body.height : 2.0 * f.body.leg_length;
  u.travel = d.norm() / height;

  // The trajectory; the turn (heading changes between successive samples, unwrapped) and the
  // level (mean hip height) are taken at the same 4 samples per count.
  u.pose.resize(static_cast<std::size_t>(u.counts * k_samples_per_count) * k_pose_floats);
  double turn = 0.0, level = 0.0, prev_heading = t.at(ia).heading_rad;
  std::size_t samples = 0;
  const auto add_heading = [&](std::size_t i) {
    double step = t.at(i).heading_rad - prev_heading;
    while (step > std::numbers::pi) step -= 2.0 * std::numbers::pi;
    while (step < -std::numbers::pi) step += 2.0 * std::numbers::pi;
    turn += step;
    prev_heading = t.at(i).heading_rad;
  };
  for (std::size_t k = a; k < b; ++k) {
    for (int s = 0; s < k_samples_per_count; ++s) {
      const double ts = g.time_s(k) + (g.time_s(k + 1) - g.time_s(k)) * s / k_samples_per_count;
      const std::size_t sample = (k - a) * k_samples_per_count + static_cast<std::size_t>(s);
      const std::size_t i0 = sample_pose(t, f.frame_time_s, ts, &u.pose[sample * k_pose_floats]);
      add_heading(i0);
      level += t.at(i0).hips.dot(up) - f.floor_height;
      ++samples;
    }
  }
  add_heading(ib);
  u.turn_deg = turn * 180.0 / std::numbers::pi;
  u.level = level / static_cast<double>(samples) / f.body.leg_length;
  u.pose_mirror = mirror_pose(u.pose);
  u.first = join_at(t, f, g.frame(a), g.beat_s(a));
  u.last = join_at(t, f, g.frame(b), g.beat_s(b > 0 ? b - 1 : b));
  return u;
}

status check_grid(const feature_set& f, const count_grid& g) {
  if (g.num_frames() != f.num_frames || std::abs(g.frame_time_s() - f.frame_time_s) > 1e-12 || g.size() < 2)
    return make_error(error_code::value,
                      "the count grid does not match the motion (frames or frame time differ)");
  return ok_status();
}

}  // namespace

result<std::vector<unit_descriptor>> describe_units(const motion& m, const body_roles& roles,
                                                    const feature_set& f, const count_grid& grid,
                                                    const segmentation& s) {
  if (status c = check_grid(f, grid); !c) return std::move(c).take_error();
  result<std::unique_ptr<root_track>> t = track_root(m, roles, f);
  if (!t) return std::move(t).take_error();
  std::vector<unit_descriptor> out;
  out.reserve(s.segments.size());
  for (const segment_span& sp : s.segments) {
    if (sp.end_count <= sp.start_count || sp.end_count >= grid.size())
      return make_error(error_code::value, "a segment lies outside the count grid");
    out.push_back(describe(**t, f, grid, sp.start_count, sp.end_count));
  }
  return out;
}

result<unit_descriptor> describe_span(const motion& m, const body_roles& roles, const feature_set& f,
                                      const count_grid& grid, std::size_t a, std::size_t b) {
  if (status c = check_grid(f, grid); !c) return std::move(c).take_error();
  if (!(a < b && b < grid.size()))
    return make_error(error_code::range, "the span is not inside the count grid");
  result<std::unique_ptr<root_track>> t = track_root(m, roles, f);
  if (!t) return std::move(t).take_error();
  return describe(**t, f, grid, a, b);
}

std::vector<float> mirror_pose(std::span<const float> pose) {
  std::vector<float> out(pose.size());
  constexpr std::size_t half = k_descriptor_points.size() / 2;
  for (std::size_t s = 0; s + k_pose_floats <= pose.size(); s += k_pose_floats) {
    for (std::size_t j = 0; j < k_descriptor_points.size(); ++j) {
      const std::size_t partner = j < half ? j + half : j - half;
      out[s + j * 3 + 0] = -pose[s + partner * 3 + 0];
      out[s + j * 3 + 1] = pose[s + partner * 3 + 1];
      out[s + j * 3 + 2] = pose[s + partner * 3 + 2];
    }
  }
  return out;
}

std::vector<float> search_key(std::span<const float> pose, int counts) {
  std::vector<float> key(k_key_floats, 0.0f);
  const std::size_t samples = pose.size() / k_pose_floats;
  if (samples == 0 || counts <= 0) return key;
  for (int i = 0; i < k_key_samples; ++i) {
    // Position in samples of the fraction (i + 0.5) / k_key_samples of the unit.
    const double x = std::clamp((i + 0.5) / k_key_samples * static_cast<double>(counts) * k_samples_per_count,
                                0.0, static_cast<double>(samples - 1));
    const std::size_t s0 = static_cast<std::size_t>(std::floor(x));
    const std::size_t s1 = std::min(s0 + 1, samples - 1);
    const float w = static_cast<float>(x - static_cast<double>(s0));
    for (std::size_t p = 0; p < k_key_points.size(); ++p) {
      for (std::size_t c = 0; c < 3; ++c) {
        const float v0 = pose[s0 * k_pose_floats + k_key_points[p] * 3 + c];
        const float v1 = pose[s1 * k_pose_floats + k_key_points[p] * 3 + c];
        key[(static_cast<std::size_t>(i) * k_key_points.size() + p) * 3 + c] = v0 + w * (v1 - v0);
      }
    }
  }
  return key;
}

}  // namespace dancecut
