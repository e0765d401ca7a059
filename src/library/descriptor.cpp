// Unit descriptors (include/dancecut/library/descriptor.h, docs/formats/library-sqlite.md).
#include "dancecut/library/descriptor.h"

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <numbers>

#include "dancecut/skeleton/forward_kinematics.h"

namespace dancecut {

namespace {

Eigen::Vector3d axis_vector(axis a) {
  Eigen::Vector3d v = Eigen::Vector3d::Zero();
  v[static_cast<int>(a)] = 1.0;
  return v;
}

// Every analysed frame of the motion in the root frame: the descriptor points as floats, the hips
// in world coordinates, the root frame's axes and its unwrapped heading.
struct root_track {
  std::size_t first = 0;    // motion frame of entry 0
  std::vector<float> pose;  // frames x k_pose_floats
  std::vector<Eigen::Vector3d> hips;
  std::vector<Eigen::Matrix3d> basis;  // rows: lateral, up, forward
  std::vector<double> heading_rad;     // unwrapped, counter-clockwise about up

  std::size_t size() const { return hips.size(); }
  std::size_t index(std::int64_t frame) const {
    const std::int64_t i = frame - static_cast<std::int64_t>(first);
    return static_cast<std::size_t>(std::clamp<std::int64_t>(i, 0, static_cast<std::int64_t>(size()) - 1));
  }
};

result<root_track> track_root(const motion& m, const body_roles& roles, const feature_set& f) {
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
  const skeleton& sk = m.skeleton;
  std::vector<std::size_t> wanted;
  const auto P = [&](role r) { return static_cast<std::size_t>(roles[r]); };
  for (role r : k_descriptor_points) wanted.push_back(P(r));
  wanted.push_back(P(role::hips));
  wanted.push_back(P(role::left_hip));
  wanted.push_back(P(role::right_hip));
  const fk_plan plan(sk, points_with_ancestors(sk, wanted), false);
  const std::size_t np = sk.num_points();
  std::vector<Eigen::Vector3d> pos(np, Eigen::Vector3d::Zero());
  std::vector<Eigen::Quaterniond> rot(np, Eigen::Quaterniond::Identity());

  root_track t;
  t.first = f.first_frame;
  const std::size_t n = m.num_frames - t.first;
  t.pose.resize(n * k_pose_floats);
  t.hips.resize(n);
  t.basis.resize(n);
  t.heading_rad.resize(n);
  const Eigen::Vector3d up = axis_vector(f.body.up);
  const Eigen::Vector3d ea = axis_vector(static_cast<axis>((static_cast<int>(f.body.up) + 1) % 3));
  const Eigen::Vector3d eb = axis_vector(static_cast<axis>((static_cast<int>(f.body.up) + 2) % 3));
  const double inv_leg = 1.0 / f.body.leg_length;
  Eigen::Vector3d lateral = ea.cross(up);  // any level axis until a frame gives one
  double prev_heading = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    plan.run(m.frame(t.first + i), pos, rot);
    Eigen::Vector3d l = pos[P(role::left_hip)] - pos[P(role::right_hip)];
    l -= l.dot(up) * up;
    if (l.norm() > 1e-9) lateral = l.normalized();
    const Eigen::Vector3d forward = lateral.cross(up);
    Eigen::Matrix3d b;
    b.row(0) = lateral;
    b.row(1) = up;
    b.row(2) = forward;
    const Eigen::Vector3d& hp = pos[P(role::hips)];
    float* out = &t.pose[i * k_pose_floats];
    for (std::size_t j = 0; j < k_descriptor_points.size(); ++j) {
      const Eigen::Vector3d local = b * (pos[P(k_descriptor_points[j])] - hp) * inv_leg;
      for (int c = 0; c < 3; ++c) out[j * 3 + static_cast<std::size_t>(c)] = static_cast<float>(local[c]);
    }
    t.hips[i] = hp;
    t.basis[i] = b;
    double h = std::atan2(forward.dot(eb), forward.dot(ea));
    if (i > 0) {
      while (h - prev_heading > std::numbers::pi) h -= 2.0 * std::numbers::pi;
      while (h - prev_heading < -std::numbers::pi) h += 2.0 * std::numbers::pi;
    }
    t.heading_rad[i] = prev_heading = h;
  }
  return t;
}

// Count position of time t on the grid: k + the fraction of count k elapsed (extrapolated past the ends).
double count_position(const count_grid& g, double t) {
  const std::vector<double>& ts = g.times_s();
  auto it = std::upper_bound(ts.begin(), ts.end(), t);
  std::size_t k = it == ts.begin() ? 0 : static_cast<std::size_t>(it - ts.begin()) - 1;
  k = std::min(k, ts.size() - 2);
  return static_cast<double>(k) + (t - ts[k]) / (ts[k + 1] - ts[k]);
}

// The pose at time t_s, interpolated linearly between the two nearest frames.
void sample_pose(const root_track& t, double frame_time_s, double t_s, float* out) {
  double x = t_s / frame_time_s - static_cast<double>(t.first);
  x = std::clamp(x, 0.0, static_cast<double>(t.size() - 1));
  const std::size_t i0 = static_cast<std::size_t>(std::floor(x));
  const std::size_t i1 = std::min(i0 + 1, t.size() - 1);
  const float w = static_cast<float>(x - static_cast<double>(i0));
  const float* a = &t.pose[i0 * k_pose_floats];
  const float* b = &t.pose[i1 * k_pose_floats];
  for (std::size_t c = 0; c < k_pose_floats; ++c) out[c] = a[c] + w * (b[c] - a[c]);
}

join_descriptor join_at(const root_track& t, const feature_set& f, std::int64_t frame, double beat_s) {
  join_descriptor j;
  const std::size_t i = t.index(frame);
  j.pose.assign(t.pose.begin() + static_cast<std::ptrdiff_t>(i * k_pose_floats),
                t.pose.begin() + static_cast<std::ptrdiff_t>((i + 1) * k_pose_floats));
  // Central difference over an eighth of a beat each side (at least one frame): short enough to
  // be the velocity at the cut, long enough to average out a frame of capture noise.
  const double dt = f.frame_time_s;
  const std::size_t h = std::max<std::size_t>(1, static_cast<std::size_t>(std::lround(beat_s / 8.0 / dt)));
  const std::size_t i0 = i >= h ? i - h : 0;
  const std::size_t i1 = std::min(i + h, t.size() - 1);
  j.velocity.assign(k_pose_floats, 0.0f);
  if (i1 > i0) {
    const double scale = beat_s / (static_cast<double>(i1 - i0) * dt);
    for (std::size_t c = 0; c < k_pose_floats; ++c)
      j.velocity[c] = static_cast<float>(
          static_cast<double>(t.pose[i1 * k_pose_floats + c] - t.pose[i0 * k_pose_floats + c]) * scale);
    const Eigen::Vector3d v = t.basis[i] * (t.hips[i1] - t.hips[i0]) * (scale / f.body.leg_length);
    for (int c = 0; c < 3; ++c) j.root_velocity[static_cast<std::size_t>(c)] = static_cast<float>(v[c]);
  }
  const Eigen::Vector3d up = axis_vector(f.body.up);
  j.root_height = static_cast<float>((t.hips[i].dot(up) - f.floor_height) / f.body.leg_length);
  const std::size_t fr = t.first + i;
  j.left_planted = fr < f.left_foot.contact.size() && f.left_foot.contact[fr] != 0;
  j.right_planted = fr < f.right_foot.contact.size() && f.right_foot.contact[fr] != 0;
  return j;
}

unit_descriptor describe(const root_track& t, const feature_set& f, const count_grid& g, std::size_t a,
                         std::size_t b) {
  unit_descriptor u;
  u.counts = static_cast<int>(b - a);
  const double beat_s = (g.time_s(b) - g.time_s(a)) / static_cast<double>(b - a);
  u.bpm = 60.0 / beat_s;
  const std::size_t ia = t.index(g.frame(a)), ib = t.index(g.frame(b));
  const std::size_t fa = t.first + ia, fb = t.first + ib;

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
  Eigen::Vector3d d = t.hips[ib] - t.hips[ia];
  d -= d.dot(up) * up;
  const double height = f.body.height > 0.0 ? f.body.height : 2.0 * f.body.leg_length;
  u.travel = d.norm() / height;
  u.turn_deg = (t.heading_rad[ib] - t.heading_rad[ia]) * 180.0 / std::numbers::pi;
  double level = 0.0;
  for (std::size_t i = ia; i <= ib; ++i) level += t.hips[i].dot(up) - f.floor_height;
  u.level = level / static_cast<double>(ib - ia + 1) / f.body.leg_length;

  u.pose.resize(static_cast<std::size_t>(u.counts * k_samples_per_count) * k_pose_floats);
  for (std::size_t k = a; k < b; ++k) {
    for (int s = 0; s < k_samples_per_count; ++s) {
      const double ts = g.time_s(k) + (g.time_s(k + 1) - g.time_s(k)) * s / k_samples_per_count;
      const std::size_t sample = (k - a) * k_samples_per_count + static_cast<std::size_t>(s);
      sample_pose(t, f.frame_time_s, ts, &u.pose[sample * k_pose_floats]);
    }
  }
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
  result<root_track> t = track_root(m, roles, f);
  if (!t) return std::move(t).take_error();
  std::vector<unit_descriptor> out;
  out.reserve(s.segments.size());
  for (const segment_span& sp : s.segments) {
    if (sp.end_count <= sp.start_count || sp.end_count >= grid.size())
      return make_error(error_code::value, "a segment lies outside the count grid");
    out.push_back(describe(*t, f, grid, sp.start_count, sp.end_count));
  }
  return out;
}

result<unit_descriptor> describe_span(const motion& m, const body_roles& roles, const feature_set& f,
                                      const count_grid& grid, std::size_t a, std::size_t b) {
  if (status c = check_grid(f, grid); !c) return std::move(c).take_error();
  if (!(a < b && b < grid.size()))
    return make_error(error_code::range, "the span is not inside the count grid");
  result<root_track> t = track_root(m, roles, f);
  if (!t) return std::move(t).take_error();
  return describe(*t, f, grid, a, b);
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
