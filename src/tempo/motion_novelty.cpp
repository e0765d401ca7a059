// Motion signals for tempo (include/dancecut/tempo/motion_novelty.h).
#include "dancecut/tempo/motion_novelty.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "dancecut/core/time.h"
#include "dancecut/features/signal.h"
#include "dancecut/features/foot_contact.h"
#include "dancecut/skeleton/forward_kinematics.h"

namespace dancecut {
namespace {

// Gaussian smoothing (sigma in samples) with edge renormalisation.
std::vector<double> smooth(const std::vector<double>& x, double sigma) {
  if (sigma < 0.3 || x.empty()) return x;
  const auto radius = static_cast<std::ptrdiff_t>(std::ceil(3.0 * sigma));
  std::vector<double> w(static_cast<std::size_t>(2 * radius + 1));
  for (std::ptrdiff_t k = -radius; k <= radius; ++k) {
    w[static_cast<std::size_t>(k + radius)] = std::exp(-0.5 * static_cast<double>(k * k) / (sigma * sigma));
  }
  const auto n = static_cast<std::ptrdiff_t>(x.size());
  std::vector<double> y(x.size());
  for (std::ptrdiff_t i = 0; i < n; ++i) {
    double acc = 0.0, ws = 0.0;
    for (std::ptrdiff_t k = -radius; k <= radius; ++k) {
      const std::ptrdiff_t j = i + k;
      if (j < 0 || j >= n) continue;
      acc += w[static_cast<std::size_t>(k + radius)] * x[static_cast<std::size_t>(j)];
      ws += w[static_cast<std::size_t>(k + radius)];
    }
    y[static_cast<std::size_t>(i)] = acc / ws;
  }
  return y;
}

// Central-difference derivative per second.
std::vector<double> derivative(const std::vector<double>& x, double rate_hz) {
  const std::size_t n = x.size();
  std::vector<double> d(n, 0.0);
  if (n < 2) return d;
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t a = i > 0 ? i - 1 : 0, b = std::min(n - 1, i + 1);
    d[i] = (x[b] - x[a]) * rate_hz / static_cast<double>(b - a);
  }
  return d;
}

}  // namespace

result<motion_signals> compute_motion_signals(const motion& m, const joint_mapping* mapping,
                                              const motion_signal_options& o) {
  if (m.num_frames < 8 || m.frame_time_s <= 0.0) {
    error e = make_error(error_code::value, "the motion has " + std::to_string(m.num_frames) +
                                                " frames; tempo estimation expects at least 8");
    e.file = m.source;
    return e;
  }
  const body_roles roles = find_body_roles(m, mapping);
  const role needed[] = {role::hips, role::left_wrist, role::right_wrist, role::left_ankle, role::right_ankle};
  if (status s = require_roles(m.skeleton, roles, needed); !s) return std::move(s).take_error();
  const body_measures body = measure_body(m, roles);
  motion_signals out;
  out.frame_rate_hz = m.fps();
  const reference_pose ref = detect_reference_pose(m);
  out.first_frame = ref.present ? ref.frame + 1 : 0;
  if (ref.present) out.notes.push_back("skipped the reference pose at frame " + std::to_string(ref.frame) + " (" + ref.reason + ")");
  fk_options fo;
  fo.first_frame = out.first_frame;
  fo.rotations = false;
  result<poses> fk = forward_kinematics(m, fo);
  if (!fk) return std::move(fk).take_error();
  const poses& p = *fk;
  const std::size_t n = p.num_frames;
  const double rate = out.frame_rate_hz;
  double height = body.height > 0.0 ? body.height : 1.0;
  out.height = height;
  const int up = body.up == axis::x ? 0 : body.up == axis::z ? 2 : 1;
  const double leg = body.leg_length > 0.0 ? body.leg_length : 0.5 * height;
  const double sigma = o.smooth_s * rate;
  const double t0 = time_at(static_cast<std::int64_t>(out.first_frame), m.frame_time_s);

  // Smoothed trajectories of every point.
  const std::size_t np = p.num_points;
  std::vector<std::array<std::vector<double>, 3>> traj(np);
  for (std::size_t j = 0; j < np; ++j) {
    for (int a = 0; a < 3; ++a) {
      std::vector<double> x(n);
      for (std::size_t f = 0; f < n; ++f) x[f] = p.position(f, j)[a];
      traj[j][static_cast<std::size_t>(a)] = smooth(x, sigma);
    }
  }
  auto speed_of = [&](std::size_t j) {
    std::array<std::vector<double>, 3> v;
    for (std::size_t a = 0; a < 3; ++a) v[a] = derivative(traj[j][a], rate);
    std::vector<double> s(n);
    for (std::size_t f = 0; f < n; ++f) s[f] = std::sqrt(v[0][f] * v[0][f] + v[1][f] * v[1][f] + v[2][f] * v[2][f]) / height;
    return s;
  };
  std::vector<std::vector<double>> speeds(np);
  for (std::size_t j = 0; j < np; ++j) speeds[j] = speed_of(j);
  out.body_speed_height_per_s.assign(n, 0.0);
  for (std::size_t j = 0; j < np; ++j) {
    for (std::size_t f = 0; f < n; ++f) out.body_speed_height_per_s[f] += speeds[j][f] / static_cast<double>(np);
  }

  // Displacement from the opening pose (mean of the first 0.25 s).
  {
    const std::size_t k = std::max<std::size_t>(1, std::min(n, static_cast<std::size_t>(std::round(0.25 * rate))));
    std::vector<std::array<double, 3>> open_pose(np, {0.0, 0.0, 0.0});
    for (std::size_t j = 0; j < np; ++j) {
      for (std::size_t a = 0; a < 3; ++a) {
        for (std::size_t f = 0; f < k; ++f) open_pose[j][a] += traj[j][a][f] / static_cast<double>(k);
      }
    }
    out.displacement_height.assign(n, 0.0);
    for (std::size_t f = 0; f < n; ++f) {
      double acc = 0.0;
      for (std::size_t j = 0; j < np; ++j) {
        double d2 = 0.0;
        for (std::size_t a = 0; a < 3; ++a) d2 += (traj[j][a][f] - open_pose[j][a]) * (traj[j][a][f] - open_pose[j][a]);
        acc += std::sqrt(d2);
      }
      out.displacement_height[f] = acc / static_cast<double>(np) / height;
    }
  }

  std::vector<role> effectors = {role::left_wrist, role::right_wrist, role::left_ankle, role::right_ankle};
  for (role r : {role::head, role::left_elbow, role::right_elbow, role::left_knee, role::right_knee}) {
    if (roles.has(r)) effectors.push_back(r);
  }
  auto make_env = [&](std::vector<double> v, const char* name, bool already_events) {
    novelty_envelope e;
    e.rate_hz = rate;
    e.start_s = t0;
    e.name = name;
    if (!already_events) {
      // "Minima" channels: invert, so that the minima become peaks of the highpassed signal.
      for (double& x : v) x = -x;
    }
    highpass_rectify_normalise(v, rate, o.highpass_s);
    e.values = std::move(v);
    return e;
  };

  // Deceleration hits: sum over effectors of max(0, -d|v|/dt).
  {
    std::vector<double> acc(n, 0.0);
    for (role r : effectors) {
      const std::vector<double> d = derivative(speeds[static_cast<std::size_t>(roles[r])], rate);
      for (std::size_t f = 0; f < n; ++f) acc[f] += std::max(0.0, -d[f]);
    }
    out.channels.push_back(make_env(std::move(acc), "deceleration", true));
  }
  // Speed minima of the effectors' mean speed.
  {
    std::vector<double> s(n, 0.0);
    for (role r : effectors) {
      const auto& sp = speeds[static_cast<std::size_t>(roles[r])];
      for (std::size_t f = 0; f < n; ++f) s[f] += sp[f] / static_cast<double>(effectors.size());
    }
    out.channels.push_back(make_env(std::move(s), "speed_minima", false));
  }
  // Weight Effort minima (Shiratori et al. 2006: sum of joint angular speeds), from local rotations.
  {
    std::vector<double> we(n, 0.0);
    std::vector<std::size_t> joints;
    for (std::size_t j = 0; j < m.skeleton.num_points(); ++j) {
      if (!m.skeleton.end_site[j] && m.skeleton.channel_count[j] > 0) joints.push_back(j);
    }
    std::vector<Eigen::Quaterniond> prev(joints.size());
    for (std::size_t f = 0; f < n; ++f) {
      const auto frame = m.frame(out.first_frame + f);
      for (std::size_t k = 0; k < joints.size(); ++k) {
        const Eigen::Quaterniond q = local_rotation(m.skeleton, frame, joints[k]);
        if (f > 0) we[f] += q.angularDistance(prev[k]) * rate;
        prev[k] = q;
      }
    }
    if (n > 1) we[0] = we[1];
    out.channels.push_back(make_env(smooth(we, sigma), "weight_effort_minima", false));
  }
  // Foot landings: upward acceleration of an ankle near the floor.
  {
    std::vector<double> acc(n, 0.0);
    for (role r : {role::left_ankle, role::right_ankle}) {
      const auto& h = traj[static_cast<std::size_t>(roles[r])][static_cast<std::size_t>(up)];
      const double floor_h = quantile_nearest_rank(h, 0.05);
      const std::vector<double> a = derivative(derivative(h, rate), rate);
      for (std::size_t f = 0; f < n; ++f) {
        if (h[f] <= floor_h + o.foot_floor_leg * leg) acc[f] += std::max(0.0, a[f]) / height;
      }
    }
    out.channels.push_back(make_env(std::move(acc), "foot_landing", true));
  }
  // Hip bounce: minima of the hip height.
  {
    const auto& h = traj[static_cast<std::size_t>(roles[role::hips])][static_cast<std::size_t>(up)];
    out.channels.push_back(make_env(h, "hip_bounce", false));
  }
  // Toe landings (Okada et al.'s landing rule with its default thresholds, features/foot_contact.h),
  // on the toes when the skeleton has them, else the ankles.
  {
    const role toes[2] = {roles.has(role::left_toe) ? role::left_toe : role::left_ankle,
                          roles.has(role::right_toe) ? role::right_toe : role::right_ankle};
    std::vector<double> heights;
    for (role r : toes) {
      for (std::size_t f = 0; f < n; ++f) heights.push_back(traj[static_cast<std::size_t>(roles[r])][static_cast<std::size_t>(up)][f]);
    }
    const double floor_h = quantile_nearest_rank(heights, 0.05);
    std::vector<double> sp(n), ac(n), ht(n);
    std::vector<std::uint8_t> contact(n);
    contact_thresholds th;
    th.landing_max_height_leg = o.landing_max_height_leg;
    for (role r : toes) {
      const auto j = static_cast<std::size_t>(roles[r]);
      std::array<std::vector<double>, 3> raw;
      for (std::size_t a = 0; a < 3; ++a) {
        raw[a].resize(n);
        for (std::size_t f = 0; f < n; ++f) raw[a][f] = p.position(f, j)[a];
        raw[a] = smooth(raw[a], o.toe_smooth_s * rate);
      }
      std::vector<Eigen::Vector3d> toe(n);
      for (std::size_t f = 0; f < n; ++f) toe[f] = Eigen::Vector3d(raw[0][f], raw[1][f], raw[2][f]);
      toe_kinematics(toe, 1.0 / rate, leg, up, floor_h, 0.0, sp, ac, ht);
      const contact_events ev = detect_contacts(sp, ac, ht, th, contact);
      for (std::size_t l : ev.landings) out.landing_times_s.push_back(t0 + time_at(static_cast<std::int64_t>(l), 1.0 / rate));
    }
    std::sort(out.landing_times_s.begin(), out.landing_times_s.end());
  }
  // Pose features: root-relative positions of the effectors, in body heights.
  const auto hips = static_cast<std::size_t>(roles[role::hips]);
  out.pose_dim = 3 * effectors.size();
  out.pose.assign(n * out.pose_dim, 0.0);
  for (std::size_t f = 0; f < n; ++f) {
    for (std::size_t k = 0; k < effectors.size(); ++k) {
      const auto j = static_cast<std::size_t>(roles[effectors[k]]);
      for (std::size_t a = 0; a < 3; ++a) {
        out.pose[f * out.pose_dim + 3 * k + a] = (traj[j][a][f] - traj[hips][a][f]) / height;
      }
    }
  }
  return out;
}

double find_dance_start(const motion_signals& s, double still_displacement_height, double& confidence) {
  const double t0 = time_at(static_cast<std::int64_t>(s.first_frame), 1.0 / s.frame_rate_hz);
  confidence = 0.3;  // no lead-in found: the dance starts at the first frame
  const std::vector<double>& d = s.displacement_height;
  const std::size_t n = d.size();
  const auto head = static_cast<std::size_t>(std::round(0.5 * s.frame_rate_hz));
  if (n < 2 * head + 2) return t0;
  // The first crossing after which the body stays away from the opening pose (over the threshold
  // for at least k_dance_start_sustain_fraction of the next k_dance_start_sustain_s): a held
  // pose's sway can cross the threshold for a moment, a dance leaves the pose for good.
  const auto sustain = std::max<std::size_t>(1, static_cast<std::size_t>(std::round(k_dance_start_sustain_s * s.frame_rate_hz)));
  std::size_t start = n;
  for (std::size_t f = 0; f < n; ++f) {
    if (d[f] < still_displacement_height) continue;
    const std::size_t end = std::min(n, f + sustain);
    std::size_t above = 0;
    for (std::size_t g = f; g < end; ++g) above += d[g] >= still_displacement_height ? 1 : 0;
    if (static_cast<double>(above) >= k_dance_start_sustain_fraction * static_cast<double>(end - f)) {
      start = f;
      break;
    }
  }
  if (start < head || start >= n) return t0;  // moving within the first 0.5 s: no lead-in
  const std::vector<double> lead(d.begin(), d.begin() + static_cast<std::ptrdiff_t>(start));
  const double noise = quantile_nearest_rank(lead, 0.9) + 0.1 * still_displacement_height;
  while (start > 0 && d[start - 1] > noise) --start;
  confidence = std::clamp(1.0 - noise / still_displacement_height, 0.0, 1.0);
  return t0 + time_at(static_cast<std::int64_t>(start), 1.0 / s.frame_rate_hz);
}

}  // namespace dancecut
