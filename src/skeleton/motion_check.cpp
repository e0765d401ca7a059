#include "dancecut/skeleton/motion_check.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "dancecut/features/signal.h"
#include "dancecut/skeleton/forward_kinematics.h"

namespace dancecut {

namespace {

// Common capture and animation rates, for the rate a suspicious take most likely has.
constexpr double k_common_fps[] = {24, 25, 30, 40, 48, 50, 60, 90, 100, 120, 240};
// Standard gravity (CGPM 1901), m/s^2.
constexpr double k_standard_gravity_m_per_s2 = 9.80665;

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  return percentile(v, 50.0);
}

// The body's centre of mass from the role points, after the segment masses and centre positions of
// de Leva (1996, "Adjustments to Zatsiorsky-Seluyanov's segment inertia parameters", J. Biomech.
// 29(9), table 4, male): head 6.9 %, trunk 43.5 % (its centre 0.44 of the way from the hips to the
// neck), upper arm 2.7 %, forearm with hand 2.2 %, thigh 14.2 %, shank 4.3 %, foot 1.4 %. A role
// that is missing takes its parent's place; the weights are renormalised over what is found.
struct centre_model {
  struct part {
    int a = -1, b = -1;  // points; the segment's centre lies at a + t (b - a)
    double t = 0.5, mass = 0.0;
  };
  std::vector<part> parts;
  std::vector<std::size_t> points;  // every point the parts use
};

centre_model make_centre_model(const body_roles& roles) {
  centre_model c;
  auto add = [&](role a, role b, double t, double mass) {
    if (!roles.has(a)) return;
    const int pa = roles[a], pb = roles.has(b) ? roles[b] : pa;
    c.parts.push_back({pa, pb, t, mass});
    c.points.push_back(static_cast<std::size_t>(pa));
    c.points.push_back(static_cast<std::size_t>(pb));
  };
  const role top = roles.has(role::neck) ? role::neck : role::chest;
  add(role::hips, top, 0.44, 43.5);
  add(role::head, role::head, 0.0, 6.9);
  for (bool left : {true, false}) {
    const auto r = [&](role l, role rr) { return left ? l : rr; };
    add(r(role::left_shoulder, role::right_shoulder), r(role::left_elbow, role::right_elbow), 0.58, 2.7);
    add(r(role::left_elbow, role::right_elbow), r(role::left_wrist, role::right_wrist), 0.55, 2.2);
    add(r(role::left_hip, role::right_hip), r(role::left_knee, role::right_knee), 0.41, 14.2);
    add(r(role::left_knee, role::right_knee), r(role::left_ankle, role::right_ankle), 0.44, 4.3);
    add(r(role::left_ankle, role::right_ankle), r(role::left_toe, role::right_toe), 0.44, 1.4);
  }
  return c;
}

Eigen::Vector3d centre_of(const centre_model& c, const std::vector<Eigen::Vector3d>& pos) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  double mass = 0.0;
  for (const auto& p : c.parts) {
    const Eigen::Vector3d& a = pos[static_cast<std::size_t>(p.a)];
    sum += p.mass * (a + p.t * (pos[static_cast<std::size_t>(p.b)] - a));
    mass += p.mass;
  }
  return sum / mass;
}

// The faster foot's and the hips' speeds over windows of k frames, 95th percentiles, in body
// heights per second (at most 4000 windows spread over the take; m.num_frames >= k + 2).
void measure_speeds(const motion& m, const body_roles& roles, const body_measures& body, std::size_t k,
                    frame_rate_check& out) {
  const skeleton& s = m.skeleton;
  const double dt = m.frame_time_s;
  const std::vector<std::size_t> wanted = {static_cast<std::size_t>(roles[role::left_ankle]),
                                           static_cast<std::size_t>(roles[role::right_ankle]),
                                           static_cast<std::size_t>(roles[role::hips])};
  const fk_plan plan(s, points_with_ancestors(s, wanted), false);
  std::vector<Eigen::Vector3d> pos(s.num_points()), later(s.num_points());
  std::vector<Eigen::Quaterniond> rot(s.num_points());
  const std::size_t windows = m.num_frames - k;
  const std::size_t step = std::max<std::size_t>(1, windows / 4000);
  std::vector<double> foot, hips;
  const double scale = 1.0 / (static_cast<double>(k) * dt * body.height);
  for (std::size_t f = 0; f < windows; f += step) {
    plan.run(m.frame(f), pos, rot);
    plan.run(m.frame(f + k), later, rot);
    double fastest = 0.0;
    for (std::size_t i = 0; i < 2; ++i)
      fastest = std::max(fastest, (later[wanted[i]] - pos[wanted[i]]).norm() * scale);
    foot.push_back(fastest);
    hips.push_back((later[wanted[2]] - pos[wanted[2]]).norm() * scale);
  }
  out.foot_p95_bh_per_s = percentile(foot, 95.0);
  out.hips_p95_bh_per_s = percentile(hips, 95.0);
}

// The body centre's downward acceleration, second difference over +-k frames, 99th percentile,
// in g (at most 4000 samples spread over the take). 0 when the take is too short. Metres from the
// unit guess (measure_body only makes one for a 1.2-2.2 m body), else the assumed height.
double measure_centre_fall(const motion& m, const body_roles& roles, const body_measures& body, std::size_t k,
                           double assumed_height_m) {
  const skeleton& s = m.skeleton;
  const double dt = m.frame_time_s;
  if (m.num_frames < 2 * k + 2) return 0.0;
  const centre_model cm = make_centre_model(roles);
  const fk_plan plan(s, points_with_ancestors(s, cm.points), false);
  std::vector<Eigen::Vector3d> p0(s.num_points()), p1(s.num_points()), p2(s.num_points());
  std::vector<Eigen::Quaterniond> rot(s.num_points());
  const auto up = static_cast<Eigen::Index>(body.up);
  const double metres_per_unit = body.unit_to_m > 0.0 ? body.unit_to_m : assumed_height_m / body.height;
  const double to_g =
      metres_per_unit / (std::pow(static_cast<double>(k) * dt, 2) * k_standard_gravity_m_per_s2);
  const std::size_t n = m.num_frames - 2 * k;
  const std::size_t step = std::max<std::size_t>(1, n / 4000);
  std::vector<double> fall;
  for (std::size_t f = 0; f < n; f += step) {
    plan.run(m.frame(f), p0, rot);
    plan.run(m.frame(f + k), p1, rot);
    plan.run(m.frame(f + 2 * k), p2, rot);
    const double accel = centre_of(cm, p0)[up] - 2.0 * centre_of(cm, p1)[up] + centre_of(cm, p2)[up];
    fall.push_back(-accel * to_g);
  }
  return percentile(fall, 99.0);
}

// The rate a suspicious take most likely has. Half the header's when both measures are inside
// their limits there: the commonest mistake, CMU's conversions declaring 120 fps for 60 fps
// capture (every shared take declared at twice its rate gets its own rate back). Otherwise the common rate
// nearest the one both measures point to: each says by how much time runs fast against the shared takes'
// medians at their true rates (feet 1.81 BH/s, fall 0.93 g; speeds scale with the rate,
// accelerations with its square), and the two ratios are averaged on a log scale. Only rates
// under the header's at which both measures are inside their limits; 0 when there is none.
double likely_frame_rate(double fps, const frame_rate_check& c) {
  const auto fits = [&](double rate) {
    const double r = rate / fps;
    return c.foot_p95_bh_per_s * r <= c.limit_bh_per_s && c.centre_fall_p99_g * r * r <= c.fall_limit_g;
  };
  for (double rate : k_common_fps) {
    if (std::abs(rate - fps / 2.0) < 0.01 * rate && fits(rate)) return rate;
  }
  const double from_feet = std::log(1.81 / std::max(c.foot_p95_bh_per_s, 1e-9));
  const double from_fall = 0.5 * std::log(0.93 / std::max(c.centre_fall_p99_g, 1e-9));
  const double target = std::log(fps) + 0.5 * (from_feet + from_fall);
  double best = 0.0, miss = 1e9;
  for (double rate : k_common_fps) {
    if (rate >= fps || !fits(rate)) continue;
    const double d = std::abs(std::log(rate) - target);
    if (d < miss) {
      miss = d;
      best = rate;
    }
  }
  return best;
}

std::string frame_rate_message(double fps, const frame_rate_check& c) {
  char buf[400];
  std::string msg;
  if (c.foot_p95_bh_per_s > c.limit_bh_per_s) {
    std::snprintf(buf, sizeof buf,
                  "the feet move at %.2f body heights per second (95th percentile; a dancing foot stays "
                  "under %.1f)",
                  c.foot_p95_bh_per_s, c.limit_bh_per_s);
    msg = buf;
  }
  if (c.centre_fall_p99_g > c.fall_limit_g) {
    std::snprintf(buf, sizeof buf,
                  "%sthe body's centre falls at %.2f g (99th percentile of its downward acceleration; a body "
                  "falls no faster than gravity, %.1f g allowing for the estimate)",
                  msg.empty() ? "" : " and ", c.centre_fall_p99_g, c.fall_limit_g);
    msg += buf;
  }
  std::snprintf(buf, sizeof buf, " at the header's %.6g fps: the declared frame rate is probably wrong%s",
                fps, c.likely_fps > 0.0 ? "" : " (too fast at any common rate)");
  msg += buf;
  if (c.likely_fps > 0.0) {
    const double r = c.likely_fps / fps;
    std::snprintf(buf, sizeof buf,
                  "; at %.6g fps the feet would move at %.2f and the centre fall at %.2f g: rerun with --fps "
                  "%.6g if that is the capture rate",
                  c.likely_fps, c.foot_p95_bh_per_s * r, c.centre_fall_p99_g * r * r, c.likely_fps);
    msg += buf;
  }
  return msg;
}

}  // namespace

frame_rate_check check_frame_rate(const motion& m, const body_roles& roles, const body_measures& body,
                                  const frame_rate_options& options) {
  frame_rate_check out;
  out.limit_bh_per_s = options.max_foot_p95_bh_per_s;
  out.fall_limit_g = options.max_centre_fall_g;
  const double dt = m.frame_time_s;
  if (!roles.has(role::left_ankle) || !roles.has(role::right_ankle) || !roles.has(role::hips) ||
      !(body.height > 0.0) || !(dt > 0.0))
    return out;
  const auto k = static_cast<std::size_t>(std::max(1.0, std::round(options.window_s / dt)));
  if (m.num_frames < k + 2) return out;
  out.measured = true;
  measure_speeds(m, roles, body, k, out);
  out.centre_fall_p99_g = measure_centre_fall(m, roles, body, k, options.assumed_height_m);
  out.suspicious = out.foot_p95_bh_per_s > out.limit_bh_per_s || out.centre_fall_p99_g > out.fall_limit_g;
  if (out.suspicious) {
    out.likely_fps = likely_frame_rate(m.fps(), out);
    out.message = frame_rate_message(m.fps(), out);
  }
  return out;
}

status override_frame_rate(motion& m, double fps) {
  if (!(fps > 0.0) || !std::isfinite(fps) || fps > 100000.0) {
    return make_error(error_code::value, "--fps must be a frame rate in (0, 100000] frames per second");
  }
  m.frame_time_s = 1.0 / fps;
  return ok_status();
}

std::string_view position_channels_name(position_channels k) {
  switch (k) {
    case position_channels::offset_copy:
      return "offset_copy";
    case position_channels::animated:
      return "animated";
    case position_channels::world:
      return "world";
  }
  return "animated";
}

channel_report inspect_channels(const motion& m, double height) {
  channel_report out;
  const skeleton& s = m.skeleton;
  const std::size_t n = s.num_points();
  std::vector<int> children(n, 0);
  for (std::size_t i = 0; i < n; ++i) {
    if (s.parents[i] >= 0) ++children[static_cast<std::size_t>(s.parents[i])];
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (s.end_site[i]) continue;
    if (children[i] == 0) ++out.leaf_joints;
    bool pos = false, rot = false;
    for (std::size_t c = 0; c < s.channel_count[i]; ++c) {
      if (is_rotation(s.channels[s.channel_begin[i] + c]))
        rot = true;
      else
        pos = true;
    }
    if (s.parents[i] < 0 && rot && !pos) out.rotation_only_root = true;
  }
  // Sampled frames, and the same frames with every non-root position channel set to its OFFSET.
  const std::size_t samples = std::min<std::size_t>(64, m.num_frames);
  std::vector<std::size_t> frames;
  for (std::size_t i = 0; i < samples; ++i)
    frames.push_back(samples > 1 ? i * (m.num_frames - 1) / (samples - 1) : 0);
  std::vector<std::vector<double>> pinned;
  for (std::size_t f : frames) {
    auto row = m.frame(f);
    std::vector<double> v(row.begin(), row.end());
    for (std::size_t i = 0; i < n; ++i) {
      if (s.parents[i] < 0) continue;
      for (std::size_t c = 0; c < s.channel_count[i]; ++c) {
        const std::size_t k = s.channel_begin[i] + c;
        if (!is_rotation(s.channels[k]))
          v[k] = s.offsets[i][static_cast<std::size_t>(channel_axis(s.channels[k]))];
      }
    }
    pinned.push_back(std::move(v));
  }
  const fk_plan plan(s);
  std::vector<std::vector<Eigen::Vector3d>> world;
  std::vector<Eigen::Vector3d> pos(n);
  std::vector<Eigen::Quaterniond> rot(n);
  for (const auto& v : pinned) {
    plan.run(v, pos, rot);
    world.push_back(pos);
  }
  const double scale = height > 0.0 ? height : 1.0;
  for (std::size_t i = 0; i < n; ++i) {
    if (s.parents[i] < 0 || s.end_site[i]) continue;
    std::vector<std::size_t> ks;
    for (std::size_t c = 0; c < s.channel_count[i]; ++c) {
      if (!is_rotation(s.channels[s.channel_begin[i] + c])) ks.push_back(s.channel_begin[i] + c);
    }
    if (ks.empty()) continue;
    const Eigen::Vector3d off(s.offsets[i][0], s.offsets[i][1], s.offsets[i][2]);
    std::vector<double> dev, to_world;
    for (std::size_t j = 0; j < frames.size(); ++j) {
      auto row = m.frame(frames[j]);
      Eigen::Vector3d t = off;
      for (std::size_t k : ks) t[channel_axis(s.channels[k])] = row[k];
      dev.push_back((t - off).norm());
      double w = 0.0;  // only the axes the channels give
      for (std::size_t k : ks) {
        const int a = channel_axis(s.channels[k]);
        w += std::pow(t[a] - world[j][i][a], 2);
      }
      to_world.push_back(std::sqrt(w));
    }
    channel_report::joint jr;
    jr.point = static_cast<int>(i);
    jr.deviation = median(dev);
    const double bone = std::max(off.norm(), 1e-3 * scale);
    if (jr.deviation <= 0.01 * bone) {
      jr.kind = position_channels::offset_copy;
      ++out.offset_copies;
    } else if (median(to_world) < 0.02 * scale && jr.deviation > 0.1 * scale) {
      jr.kind = position_channels::world;
      ++out.world;
    } else {
      jr.kind = position_channels::animated;
      ++out.animated;
    }
    out.position_joints.push_back(jr);
  }
  char buf[300];
  if (out.offset_copies > 0) {
    std::snprintf(
        buf, sizeof buf,
        "%zu joint(s) carry position channels that repeat their OFFSET: read as the bone (rest lengths kept)",
        out.offset_copies);
    out.assumptions.emplace_back(buf);
  }
  if (out.animated > 0) {
    std::snprintf(buf, sizeof buf,
                  "%zu non-root joint(s) have position channels that move: each replaces that joint's "
                  "OFFSET, as three.js, "
                  "assimp and Blender read them",
                  out.animated);
    out.assumptions.emplace_back(buf);
  }
  if (out.world > 0) {
    std::snprintf(
        buf, sizeof buf,
        "%zu joint(s) have position channels holding world coordinates: ignored, their OFFSET is used so the "
        "bones keep their rest lengths",
        out.world);
    out.assumptions.emplace_back(buf);
  }
  if (out.rotation_only_root) {
    out.assumptions.emplace_back(
        "a root has rotation channels only: the body turns in place and does not travel");
  }
  if (out.leaf_joints > 0) {
    std::snprintf(buf, sizeof buf,
                  "%zu joint(s) end a chain with no End Site: the joint itself is the chain's end",
                  out.leaf_joints);
    out.assumptions.emplace_back(buf);
  }
  return out;
}

std::size_t pin_world_position_channels(motion& m, const channel_report& report) {
  const skeleton& s = m.skeleton;
  std::size_t changed = 0;
  for (const auto& j : report.position_joints) {
    if (j.kind != position_channels::world) continue;
    const auto i = static_cast<std::size_t>(j.point);
    for (std::size_t f = 0; f < m.num_frames; ++f) {
      auto row = m.frame(f);
      for (std::size_t c = 0; c < s.channel_count[i]; ++c) {
        const std::size_t k = s.channel_begin[i] + c;
        if (!is_rotation(s.channels[k]))
          row[k] = s.offsets[i][static_cast<std::size_t>(channel_axis(s.channels[k]))];
      }
    }
    ++changed;
  }
  return changed;
}

std::vector<std::string> prepare_for_analysis(motion& m, bool pin_world_positions, bool check_rate) {
  std::vector<std::string> warnings;
  const body_roles roles = find_body_roles(m);
  const body_measures body = measure_body(m, roles);
  if (pin_world_positions) {
    const channel_report ch = inspect_channels(m, body.height);
    if (ch.world > 0) {
      pin_world_position_channels(m, ch);
      warnings.push_back(std::to_string(ch.world) +
                         " joint(s) have position channels holding world coordinates: ignored, the OFFSETs "
                         "are used so the bones keep their rest lengths");
    }
  }
  if (check_rate) {
    const frame_rate_check fr = check_frame_rate(m, roles, body);
    if (fr.suspicious) warnings.push_back(fr.message);
  }
  return warnings;
}

}  // namespace dancecut
