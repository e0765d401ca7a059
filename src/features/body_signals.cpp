#include "dancecut/features/body_signals.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>

#include "analysis/detail/from_pass.h"
#include "dancecut/features/feature_set.h"

namespace dancecut {

namespace {

constexpr double k_deg = 180.0 / std::numbers::pi;

// The joints the body signals read.
constexpr std::array<role, 9> k_body_signal_roles = {
    role::hips,          role::left_hip,       role::right_hip, role::left_ankle, role::right_ankle,
    role::left_shoulder, role::right_shoulder, role::neck,      role::head};

// Heading (degrees) of a horizontal direction: the angle of its two floor components.
double heading_of(const Eigen::Vector3d& v, int a, int b) { return std::atan2(v[a], v[b]) * k_deg; }

// Adds whole turns so consecutive values differ by less than half a turn.
void unwrap_deg(std::vector<double>& x) {
  double prev = std::numeric_limits<double>::quiet_NaN(), offset = 0.0;
  for (double& v : x) {
    if (!std::isfinite(v)) continue;
    if (std::isfinite(prev)) {
      double d = v + offset - prev;
      while (d > 180.0) offset -= 360.0, d -= 360.0;
      while (d < -180.0) offset += 360.0, d += 360.0;
    }
    v += offset;
    prev = v;
  }
}

double wrap180(double d) {
  while (d > 180.0) d -= 360.0;
  while (d < -180.0) d += 360.0;
  return d;
}

}  // namespace

std::span<const role> detail::body_signal_roles() { return k_body_signal_roles; }

body_signals detail::body_signals_from_pass(const motion& m, const body_roles& roles, const feature_set& f,
                                            const pose_pass& pass) {
  const std::size_t n = m.num_frames;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  body_signals b;
  for (auto* v : {&b.hip_height_leg, &b.heading_deg, &b.floor_a_body, &b.floor_b_body, &b.hip_sway_leg,
                  &b.chest_twist_deg, &b.head_tilt_deg})
    v->assign(n, nan);
  const auto P = [&](role r) { return static_cast<std::size_t>(roles[r]); };
  if (!roles.has(role::hips) || !roles.has(role::left_hip) || !roles.has(role::right_hip) ||
      !(f.body.leg_length > 0.0))
    return b;
  const bool head =
      roles.has(role::neck) && roles.has(role::head) && pass.has(P(role::neck)) && pass.has(P(role::head));
  const int up = static_cast<int>(f.body.up);
  const int ha = (up + 1) % 3, hb = (up + 2) % 3;  // the floor's two axes
  const double inv_leg = 1.0 / f.body.leg_length;
  const double inv_height = f.body.height > 0.0 ? 1.0 / f.body.height : inv_leg * 0.5;
  for (std::size_t fr = f.first_frame; fr < n; ++fr) {
    const std::size_t q = fr - pass.first_frame;
    const auto pos = [&](role r) { return pass.position(P(r), q); };
    const Eigen::Vector3d hp = pos(role::hips);
    Eigen::Vector3d hip_line = pos(role::left_hip) - pos(role::right_hip);
    hip_line[up] = 0.0;
    b.hip_height_leg[fr] = (hp[up] - f.floor_height) * inv_leg;
    b.floor_a_body[fr] = hp[ha] * inv_height;
    b.floor_b_body[fr] = hp[hb] * inv_height;
    // The facing direction is the hip line turned a quarter about up; its heading is the hip
    // line's heading minus 90 (a constant: only changes of it matter).
    const double hip_heading = heading_of(hip_line, ha, hb);
    b.heading_deg[fr] = hip_heading;
    const double lateral = hip_line.norm();
    if (lateral > 0.0) {
      const Eigen::Vector3d mid = 0.5 * (pos(role::left_ankle) + pos(role::right_ankle));
      Eigen::Vector3d off = hp - mid;
      off[up] = 0.0;
      b.hip_sway_leg[fr] = off.dot(hip_line / lateral) * inv_leg;
    }
    Eigen::Vector3d sh_line = pos(role::left_shoulder) - pos(role::right_shoulder);
    sh_line[up] = 0.0;
    if (sh_line.norm() > 0.0 && lateral > 0.0)
      b.chest_twist_deg[fr] = wrap180(heading_of(sh_line, ha, hb) - hip_heading);
    if (head) {
      const Eigen::Vector3d trunk = pos(role::neck) - hp, neck = pos(role::head) - pos(role::neck);
      if (trunk.norm() > 0.0 && neck.norm() > 0.0)
        b.head_tilt_deg[fr] =
            std::acos(std::clamp(trunk.normalized().dot(neck.normalized()), -1.0, 1.0)) * k_deg;
    }
  }
  unwrap_deg(b.heading_deg);
  return b;
}

body_signals extract_body_signals(const motion& m, const body_roles& roles, const feature_set& f) {
  const std::size_t np = m.skeleton.num_points();
  std::vector<std::uint8_t> store(np, 0);
  for (role r : k_body_signal_roles)
    if (roles.has(r) && static_cast<std::size_t>(roles[r]) < np)
      store[static_cast<std::size_t>(roles[r])] = 1;
  const bool enough = m.frame_time_s > 0.0 && m.num_frames > f.first_frame;
  const detail::pose_pass pass =
      enough ? detail::run_pose_pass(m, store, np, f.first_frame) : detail::pose_pass{};
  return detail::body_signals_from_pass(m, roles, f, pass);
}

}  // namespace dancecut
