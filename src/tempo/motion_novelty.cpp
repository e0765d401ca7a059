// Motion signals for tempo (include/dancecut/tempo/motion_novelty.h).
#include "dancecut/tempo/motion_novelty.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "analysis/detail/from_pass.h"
#include "dancecut/core/parallel.h"
#include "dancecut/core/time.h"
#include "dancecut/features/foot_contact.h"
#include "dancecut/features/signal.h"
#include "dancecut/features/weight_effort.h"

namespace dancecut {
namespace {

std::vector<double> smoothed(std::span<const double> x, double sigma_samples) {
  std::vector<double> y(x.size());
  gaussian_smooth(x, sigma_samples, y);
  return y;
}

std::vector<double> derivative_of(std::span<const double> x, double dt) {
  std::vector<double> d(x.size());
  derivative(x, dt, d);
  return d;
}

}  // namespace

result<motion_signals> compute_motion_signals(const motion& m, const joint_mapping* mapping,
                                              const motion_signal_options& o) {
  const body_roles roles = find_body_roles(m, mapping);
  const reference_pose ref = detect_reference_pose(m);
  const std::vector<std::uint8_t> every_point(m.skeleton.num_points(), 1);
  const std::size_t first = ref.present ? ref.frame + 1 : 0;
  if (m.num_frames < 8 || m.frame_time_s <= 0.0) return detail::signals_from_pass(m, roles, {}, ref, {}, o);
  const detail::pose_pass pass = detail::run_pose_pass(m, every_point, m.skeleton.num_points(), first);
  return detail::signals_from_pass(m, roles, measure_body(m, roles), ref, pass, o);
}

namespace {

// What every step of the motion signals reads: the pass, the body and the frames analysed.
struct signal_context {
  const body_roles& roles;
  const detail::pose_pass& pass;
  const motion_signal_options& o;
  std::size_t off = 0;  // pass frame of signal frame 0
  std::size_t n = 0;    // frames analysed
  double rate = 0.0, dt = 0.0, height = 1.0, leg = 0.5, sigma = 0.0, t0 = 0.0;
  int up = 1;
  std::vector<role> effectors;  // wrists, ankles, then head, elbows, knees when present
  role toes[2] = {role::left_toe, role::right_toe};
  std::vector<std::vector<double>> heights;  // smoothed height (up axis) kept per point (hips, ankles, toes)
  std::vector<std::vector<double>> speeds;               // speeds kept (effectors), body heights / s

  std::span<const double> raw(std::size_t j, int a) const { return pass.axis(j, a).subspan(off, n); }
  const std::vector<double>& height_of(role r) const { return heights[static_cast<std::size_t>(roles[r])]; }
  const std::vector<double>& speed_of(role r) const { return speeds[static_cast<std::size_t>(roles[r])]; }
};

// Frames of one chunk of point_trajectories; below two of them the pass is one chunk.
constexpr std::size_t k_trajectory_chunk_frames = 4096;

// Every point's smoothed trajectory and speed: the body speed and the displacement from the
// opening pose (mean of the first 0.25 s) average all of them; the pose (root-relative positions
// of the effectors, in body heights, per frame) is made from them as they go, and only the heights
// and speeds read by the later steps are kept. Long takes go in chunks of frames on the cores
// (core/parallel.h), each chunk one point at a time with its buffers reused: a chunk smooths its
// frames plus a margin on either side wider than the kernel (3 sigma, features/signal.h) and the
// derivative's one frame, so its frames get the numbers of the whole signal, and each frame sums
// the points in the same order.
void point_trajectories(signal_context& c, std::size_t num_points, motion_signals& out) {
  const std::size_t n = c.n;
  std::vector<std::uint8_t> keep_height(num_points, 0), keep_speed(num_points, 0), in_pose(num_points, 0);
  for (role r : c.effectors) keep_speed[static_cast<std::size_t>(c.roles[r])] = 1;
  for (role r : {role::hips, role::left_ankle, role::right_ankle, c.toes[0], c.toes[1]})
    keep_height[static_cast<std::size_t>(c.roles[r])] = 1;
  const auto hips = static_cast<std::size_t>(c.roles[role::hips]);
  for (role r : c.effectors) in_pose[static_cast<std::size_t>(c.roles[r])] = 1;
  in_pose[hips] = 1;
  c.heights.assign(num_points, {});
  c.speeds.assign(num_points, {});
  for (std::size_t j = 0; j < num_points; ++j) {
    if (keep_height[j]) c.heights[j].resize(n);
    if (keep_speed[j]) c.speeds[j].resize(n);
  }
  out.pose_dim = 3 * c.effectors.size();
  out.pose.resize(n * out.pose_dim);
  out.body_speed_height_per_s.assign(n, 0.0);
  out.displacement_height.assign(n, 0.0);
  const std::size_t k_open =
      std::max<std::size_t>(1, std::min(n, static_cast<std::size_t>(std::round(0.25 * c.rate))));
  const auto margin = static_cast<std::size_t>(std::ceil(3.0 * c.sigma)) + 2;
  // The opening pose of every point, from the smoothed first k_open frames (and the margin).
  std::vector<std::array<double, 3>> open_pose(num_points, {0.0, 0.0, 0.0});
  {
    const std::size_t len = std::min(n, k_open + margin);
    std::vector<double> tj(len);
    for (std::size_t j = 0; j < num_points; ++j) {
      for (std::size_t a = 0; a < 3; ++a) {
        gaussian_smooth(c.raw(j, static_cast<int>(a)).subspan(0, len), c.sigma, tj);
        for (std::size_t f = 0; f < k_open; ++f) open_pose[j][a] += tj[f] / static_cast<double>(k_open);
      }
    }
  }
  const std::size_t chunks = n >= 2 * k_trajectory_chunk_frames ? n / k_trajectory_chunk_frames : 1;
  parallel_for(chunks, [&](std::size_t k) {
    const std::size_t f0 = n * k / chunks, f1 = n * (k + 1) / chunks;  // the chunk's frames
    const std::size_t s0 = chunks == 1 ? 0 : f0 - std::min(f0, margin),
                      s1 = chunks == 1 ? n : std::min(n, f1 + margin);
    const std::size_t len = s1 - s0, at = f0 - s0;  // the smoothed span, and where the chunk starts in it
    std::array<std::vector<double>, 3> tj, v;
    for (std::size_t a = 0; a < 3; ++a) {
      tj[a].resize(len);
      v[a].resize(len);
    }
    std::vector<double> sp(f1 - f0), distance_sum(f1 - f0, 0.0);
    std::vector<std::array<std::vector<double>, 3>> pose_traj(num_points);  // the chunk's frames
    double* const body_speed = out.body_speed_height_per_s.data() + f0;
    for (std::size_t j = 0; j < num_points; ++j) {
      for (std::size_t a = 0; a < 3; ++a) {
        gaussian_smooth(c.raw(j, static_cast<int>(a)).subspan(s0, len), c.sigma, tj[a]);
        derivative(tj[a], c.dt, v[a]);
      }
      for (std::size_t f = 0; f < sp.size(); ++f) {
        const std::size_t i = at + f;
        sp[f] = std::sqrt(v[0][i] * v[0][i] + v[1][i] * v[1][i] + v[2][i] * v[2][i]) / c.height;
      }
      for (std::size_t f = 0; f < sp.size(); ++f) body_speed[f] += sp[f] / static_cast<double>(num_points);
      const std::array<double, 3>& o = open_pose[j];
      for (std::size_t f = 0; f < sp.size(); ++f) {
        double d2 = 0.0;
        for (std::size_t a = 0; a < 3; ++a) d2 += (tj[a][at + f] - o[a]) * (tj[a][at + f] - o[a]);
        distance_sum[f] += std::sqrt(d2);
      }
      const auto chunk_of = [&](std::size_t a) { return tj[a].begin() + static_cast<std::ptrdiff_t>(at); };
      if (keep_height[j])
        std::copy_n(chunk_of(static_cast<std::size_t>(c.up)), sp.size(),
                    c.heights[j].begin() + static_cast<std::ptrdiff_t>(f0));
      if (in_pose[j])
        for (std::size_t a = 0; a < 3; ++a)
          pose_traj[j][a].assign(chunk_of(a), chunk_of(a) + static_cast<std::ptrdiff_t>(sp.size()));
      if (keep_speed[j])
        std::copy(sp.begin(), sp.end(), c.speeds[j].begin() + static_cast<std::ptrdiff_t>(f0));
    }
    for (std::size_t f = 0; f < sp.size(); ++f)
      out.displacement_height[f0 + f] = distance_sum[f] / static_cast<double>(num_points) / c.height;
    const std::array<std::vector<double>, 3>& h = pose_traj[hips];
    for (std::size_t f = 0; f < sp.size(); ++f) {
      double* const row = out.pose.data() + (f0 + f) * out.pose_dim;
      for (std::size_t e = 0; e < c.effectors.size(); ++e) {
        const std::array<std::vector<double>, 3>& t =
            pose_traj[static_cast<std::size_t>(c.roles[c.effectors[e]])];
        for (std::size_t a = 0; a < 3; ++a) row[3 * e + a] = (t[a][f] - h[a][f]) / c.height;
      }
    }
  });
}

// One envelope channel: "minima" channels are inverted first (their minima become peaks), then
// high-passed, rectified and normalised.
novelty_envelope make_channel(const signal_context& c, std::vector<double> v, motion_channel kind,
                              bool already_events) {
  novelty_envelope e;
  e.rate_hz = c.rate;
  e.start_s = c.t0;
  e.name = motion_channel_name(kind);
  if (!already_events) {
    for (double& x : v) x = -x;
  }
  highpass_rectify_normalise(v, c.rate, c.o.highpass_s);
  e.values = std::move(v);
  return e;
}

// Deceleration hits: sum over effectors of max(0, -d|v|/dt).
novelty_envelope deceleration_channel(const signal_context& c) {
  std::vector<double> acc(c.n, 0.0);
  for (role r : c.effectors) {
    const std::vector<double> d = derivative_of(c.speed_of(r), c.dt);
    for (std::size_t f = 0; f < c.n; ++f) acc[f] += std::max(0.0, -d[f]);
  }
  return make_channel(c, std::move(acc), motion_channel::deceleration, true);
}

// Speed minima of the effectors' mean speed.
novelty_envelope speed_minima_channel(const signal_context& c) {
  std::vector<double> s(c.n, 0.0);
  for (role r : c.effectors) {
    const auto& sp = c.speed_of(r);
    for (std::size_t f = 0; f < c.n; ++f) s[f] += sp[f] / static_cast<double>(c.effectors.size());
  }
  return make_channel(c, std::move(s), motion_channel::speed_minima, false);
}

// Weight Effort minima (Shiratori et al. 2006: sum of joint angular speeds, features/weight_effort.h)
// from the pass, with the body's turning (the roots' rotation) counted too and each frame taking
// the step that arrives at it: the channel's definition since it was introduced (docs/tempo.md).
novelty_envelope weight_effort_channel(const signal_context& c) {
  std::vector<double> we(c.n, 0.0);
  for (std::size_t f = 1; f < c.n; ++f)
    we[f] = c.pass.forward_root_turn[c.off + f - 1] + c.pass.forward_effort[c.off + f - 1];
  if (c.n > 1) we[0] = we[1];
  return make_channel(c, smoothed(we, c.sigma), motion_channel::weight_effort_minima, false);
}

// Foot landings: upward acceleration of an ankle near the floor.
novelty_envelope foot_landing_channel(const signal_context& c) {
  std::vector<double> acc(c.n, 0.0);
  for (role r : {role::left_ankle, role::right_ankle}) {
    const auto& h = c.height_of(r);
    const double floor_h = quantile_nearest_rank(h, 0.05);
    const std::vector<double> a = derivative_of(derivative_of(h, c.dt), c.dt);
    for (std::size_t f = 0; f < c.n; ++f) {
      if (h[f] <= floor_h + c.o.foot_floor_leg * c.leg) acc[f] += std::max(0.0, a[f]) / c.height;
    }
  }
  return make_channel(c, std::move(acc), motion_channel::foot_landing, true);
}

// Hip bounce: minima of the hip height.
novelty_envelope hip_bounce_channel(const signal_context& c) {
  return make_channel(c, c.height_of(role::hips), motion_channel::hip_bounce, false);
}

// Toe landings (Okada et al.'s landing rule with its default thresholds, features/foot_contact.h),
// on the toes when the skeleton has them, else the ankles; capture seconds, sorted.
std::vector<double> toe_landings(const signal_context& c) {
  const std::size_t n = c.n;
  std::vector<double> heights;
  for (role r : c.toes) {
    const auto& h = c.height_of(r);
    heights.insert(heights.end(), h.begin(), h.end());
  }
  const double floor_h = quantile_nearest_rank(heights, 0.05);
  std::vector<double> sp(n), ac(n), ht(n), times;
  std::vector<std::uint8_t> contact(n);
  contact_thresholds th;
  th.landing_max_height_leg = c.o.landing_max_height_leg;
  for (role r : c.toes) {
    const auto j = static_cast<std::size_t>(c.roles[r]);
    std::array<std::vector<double>, 3> xyz;
    for (int a = 0; a < 3; ++a)
      xyz[static_cast<std::size_t>(a)] = smoothed(c.raw(j, a), c.o.toe_smooth_s * c.rate);
    std::vector<Eigen::Vector3d> toe(n);
    for (std::size_t f = 0; f < n; ++f) toe[f] = Eigen::Vector3d(xyz[0][f], xyz[1][f], xyz[2][f]);
    toe_kinematics(toe, c.dt, c.leg, c.up, floor_h, 0.0, sp, ac, ht);
    const contact_events ev = detect_contacts(sp, ac, ht, th, contact);
    for (std::size_t l : ev.landings) times.push_back(c.t0 + time_at(static_cast<std::int64_t>(l), c.dt));
  }
  std::sort(times.begin(), times.end());
  return times;
}

}  // namespace

std::string_view motion_channel_name(motion_channel k) {
  switch (k) {
    case motion_channel::deceleration:
      return "deceleration";
    case motion_channel::speed_minima:
      return "speed_minima";
    case motion_channel::weight_effort_minima:
      return "weight_effort_minima";
    case motion_channel::foot_landing:
      return "foot_landing";
    case motion_channel::hip_bounce:
      return "hip_bounce";
  }
  return "deceleration";
}

result<motion_signals> detail::signals_from_pass(const motion& m, const body_roles& roles,
                                                 const body_measures& body, const reference_pose& ref,
                                                 const pose_pass& p, const motion_signal_options& o) {
  if (m.num_frames < 8 || m.frame_time_s <= 0.0) {
    return with_file(make_error(error_code::value, "the motion has " + std::to_string(m.num_frames) +
                                                       " frames; tempo estimation expects at least 8"),
                     m.source);
  }
  const role needed[] = {role::hips, role::left_wrist, role::right_wrist, role::left_ankle,
                         role::right_ankle};
  if (status s = require_roles(m.skeleton, roles, needed); !s) return std::move(s).take_error();
  motion_signals out;
  out.frame_rate_hz = m.fps();
  out.first_frame = ref.present ? ref.frame + 1 : 0;
  if (ref.present)
    out.notes.push_back("skipped the reference pose at frame " + std::to_string(ref.frame) + " (" +
                        ref.reason + ")");
  signal_context c{roles, p, o, 0, 0, 0.0, 0.0, 1.0, 0.5, 0.0, 0.0, 1, {}, {role::left_toe, role::right_toe},
                   {},    {}};
  c.off = out.first_frame - p.first_frame;
  c.n = m.num_frames - out.first_frame;
  c.rate = out.frame_rate_hz;
  c.dt = m.frame_time_s;
  c.height = body.height > 0.0 ? body.height : 1.0;
  out.height = c.height;
  c.up = body.up == axis::x ? 0 : body.up == axis::z ? 2 : 1;
  c.leg = body.leg_length > 0.0 ? body.leg_length : 0.5 * c.height;
  c.sigma = o.smooth_s * c.rate;
  c.t0 = time_at(static_cast<std::int64_t>(out.first_frame), m.frame_time_s);
  c.effectors = {role::left_wrist, role::right_wrist, role::left_ankle, role::right_ankle};
  for (role r : {role::head, role::left_elbow, role::right_elbow, role::left_knee, role::right_knee}) {
    if (roles.has(r)) c.effectors.push_back(r);
  }
  c.toes[0] = roles.has(role::left_toe) ? role::left_toe : role::left_ankle;
  c.toes[1] = roles.has(role::right_toe) ? role::right_toe : role::right_ankle;

  point_trajectories(c, m.skeleton.num_points(), out);
  // The channels and the toe landings read the heights and speeds and write their own results:
  // side by side on long takes.
  const auto channels = [&] {
    out.channels.push_back(deceleration_channel(c));
    out.channels.push_back(speed_minima_channel(c));
    out.channels.push_back(weight_effort_channel(c));
    out.channels.push_back(foot_landing_channel(c));
    out.channels.push_back(hip_bounce_channel(c));
  };
  const auto landings = [&] { out.landing_times_s = toe_landings(c); };
  if (c.n >= 2 * k_trajectory_chunk_frames) {
    parallel_invoke(landings, channels);
  } else {
    channels();
    landings();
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
  std::vector<double> lead(d.begin(), d.begin() + static_cast<std::ptrdiff_t>(start));
  double noise = quantile_nearest_rank(lead, 0.9) + 0.1 * still_displacement_height;
  if (noise >= still_displacement_height && *std::max_element(lead.begin(), lead.end()) >=
                                                k_dance_start_moving_lead_ratio * still_displacement_height) {
    // No still lead-in: a dance that keeps coming back near its opening pose starts where it
    // first leaves it.
    start = 0;
    while (start < n && d[start] < still_displacement_height) ++start;
    if (start < head) return t0;
    lead.assign(d.begin(), d.begin() + static_cast<std::ptrdiff_t>(start));
    noise = quantile_nearest_rank(lead, 0.9) + 0.1 * still_displacement_height;
  }
  while (start > 0 && d[start - 1] > noise) --start;
  confidence = std::clamp(1.0 - noise / still_displacement_height, 0.0, 1.0);
  return t0 + time_at(static_cast<std::int64_t>(start), 1.0 / s.frame_rate_hz);
}

}  // namespace dancecut
