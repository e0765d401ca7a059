#include "dancecut/export/reroot.h"

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "dancecut/skeleton/euler.h"
#include "dancecut/skeleton/forward_kinematics.h"

namespace dancecut {
namespace {

constexpr double k_deg = std::numbers::pi / 180.0;

int axis_index(axis a) { return a == axis::x ? 0 : (a == axis::y ? 1 : 2); }

Eigen::Vector3d unit(int a) {
  Eigen::Vector3d v = Eigen::Vector3d::Zero();
  v[a] = 1.0;
  return v;
}

Eigen::Vector3d to_eigen(const std::array<double, 3>& a) { return {a[0], a[1], a[2]}; }
std::array<double, 3> to_array(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

// How one root's channels are rewritten.
struct root_plan {
  std::size_t point = 0;
  std::array<int, 3> position_channel{-1, -1, -1};  // channel index (in a frame) per axis
  std::vector<int> rotation_channels;               // channel indices in file order
  std::vector<int> rotation_axes;                   // their axes
  enum class mode { none, add_first, solve } how = mode::none;
};

}  // namespace

std::array<double, 3> reroot_forward_axis(axis up) {
  if (up == axis::z) return {0.0, 1.0, 0.0};
  return {0.0, 0.0, 1.0};
}

result<std::array<double, 3>> facing_at(const motion& m, std::size_t frame, const body_roles& roles, axis up) {
  if (frame >= m.num_frames) {
    return make_error(error_code::range, m.source + ": frame " + std::to_string(frame) + " is past the end (" +
                                             std::to_string(m.num_frames) + " frames)");
  }
  const std::size_t np = m.skeleton.num_points();
  std::vector<Eigen::Vector3d> pos(np);
  std::vector<Eigen::Quaterniond> rot(np);
  forward_kinematics_frame(m.skeleton, m.frame(frame), pos, rot);
  const int u = axis_index(up);
  const Eigen::Vector3d up_vec = unit(u);
  const auto on_floor = [&](Eigen::Vector3d v) -> Eigen::Vector3d {
    v[u] = 0.0;
    const double n = v.norm();
    return n > 1e-9 ? Eigen::Vector3d(v / n) : Eigen::Vector3d::Zero();
  };
  const std::array<std::pair<role, role>, 2> pairs = {{{role::left_hip, role::right_hip},
                                                        {role::left_shoulder, role::right_shoulder}}};
  for (const auto& [l, r] : pairs) {
    if (!roles.has(l) || !roles.has(r)) continue;
    const Eigen::Vector3d lateral = pos[static_cast<std::size_t>(roles[l])] - pos[static_cast<std::size_t>(roles[r])];
    const Eigen::Vector3d f = on_floor(lateral.cross(up_vec));
    if (f.squaredNorm() > 0.5) return to_array(f);
  }
  // Neither pair: the root's orientation applied to the forward axis.
  const Eigen::Vector3d f = on_floor(rot[0] * to_eigen(reroot_forward_axis(up)));
  if (f.squaredNorm() > 0.5) return to_array(f);
  return reroot_forward_axis(up);
}

result<reroot_transform> reroot_transform_at(const motion& m, std::size_t frame, const body_roles& roles, axis up) {
  auto f = facing_at(m, frame, roles, up);
  if (!f) return f.error();
  const int u = axis_index(up);
  const Eigen::Vector3d up_vec = unit(u);
  const Eigen::Vector3d from = to_eigen(*f);
  const Eigen::Vector3d to = to_eigen(reroot_forward_axis(up));
  reroot_transform t;
  t.up = up;
  t.forward_before = *f;
  t.yaw_deg = std::atan2(from.cross(to).dot(up_vec), from.dot(to)) / k_deg;

  const std::size_t np = m.skeleton.num_points();
  std::vector<Eigen::Vector3d> pos(np);
  std::vector<Eigen::Quaterniond> rot(np);
  forward_kinematics_frame(m.skeleton, m.frame(frame), pos, rot);
  const std::size_t centre = roles.has(role::hips) ? static_cast<std::size_t>(roles[role::hips]) : 0;
  Eigen::Vector3d c = pos[centre];
  c[u] = 0.0;
  t.translation = to_array(c);
  return t;
}

status apply_reroot(motion& m, const reroot_transform& t, std::size_t begin, std::size_t end) {
  if (begin > end || end > m.num_frames) {
    return make_error(error_code::range, m.source + ": reroot frames [" + std::to_string(begin) + ", " +
                                             std::to_string(end) + ") are outside the motion's " +
                                             std::to_string(m.num_frames) + " frames");
  }
  const skeleton& s = m.skeleton;
  const int u = axis_index(t.up);
  const Eigen::Vector3d up_vec = unit(u);
  const Eigen::Matrix3d q = Eigen::AngleAxisd(t.yaw_deg * k_deg, up_vec).toRotationMatrix();
  const Eigen::Vector3d c = to_eigen(t.translation);
  const bool turns = std::abs(std::remainder(t.yaw_deg, 360.0)) > 1e-12;
  const bool moves = c.squaredNorm() > 0.0;

  // Check every root first, so nothing changes on failure.
  std::vector<root_plan> plans;
  for (std::size_t p = 0; p < s.num_points(); ++p) {
    if (s.parents[p] != -1) continue;
    root_plan rp;
    rp.point = p;
    for (std::uint32_t ch = s.channel_begin[p]; ch < s.channel_begin[p] + s.channel_count[p]; ++ch) {
      const channel kind = s.channels[ch];
      if (is_rotation(kind)) {
        rp.rotation_channels.push_back(static_cast<int>(ch));
        rp.rotation_axes.push_back(channel_axis(kind));
      } else {
        rp.position_channel[static_cast<std::size_t>(channel_axis(kind))] = static_cast<int>(ch);
      }
    }
    for (int a = 0; a < 3; ++a) {
      if (a == u || rp.position_channel[static_cast<std::size_t>(a)] >= 0 || (!turns && !moves)) continue;
      return make_error(error_code::usage, m.source + ": --reroot moves the root '" + s.names[p] + "' along " +
                                               std::string(1, static_cast<char>('X' + a)) +
                                               ", but it has no " + std::string(1, static_cast<char>('X' + a)) +
                                               "position channel");
    }
    if (turns) {
      const auto& ax = rp.rotation_axes;
      if (!ax.empty() && ax.front() == u) {
        rp.how = root_plan::mode::add_first;
      } else if (ax.size() == 3 && ax[0] != ax[1] && ax[1] != ax[2] && ax[0] != ax[2]) {
        rp.how = root_plan::mode::solve;
      } else {
        std::string names;
        for (int a : ax) names += std::string(names.empty() ? "" : " ") + static_cast<char>('X' + a) + "rotation";
        return make_error(error_code::usage,
                          m.source + ": --reroot turns the root '" + s.names[p] + "' about " +
                              std::string(1, static_cast<char>('X' + u)) + ", but its rotation channels (" +
                              (names.empty() ? std::string("none") : names) +
                              ") cannot express that: expected the up axis first, or three distinct axes");
      }
    }
    plans.push_back(std::move(rp));
  }

  for (const root_plan& rp : plans) {
    const Eigen::Vector3d offset = to_eigen(s.offsets[rp.point]);
    std::array<double, 3> prev{};
    for (std::size_t f = begin; f < end; ++f) {
      std::span<double> v = m.frame(f);
      // Position: offset + p' = Q (offset + p - c).
      Eigen::Vector3d p = Eigen::Vector3d::Zero();
      for (int a = 0; a < 3; ++a) {
        const int ch = rp.position_channel[static_cast<std::size_t>(a)];
        if (ch >= 0) p[a] = v[static_cast<std::size_t>(ch)];
      }
      const Eigen::Vector3d w = q * (offset + p - c) - offset;
      for (int a = 0; a < 3; ++a) {
        const int ch = rp.position_channel[static_cast<std::size_t>(a)];
        if (ch >= 0) v[static_cast<std::size_t>(ch)] = w[a];
      }
      // Rotation: R' = Q R.
      if (rp.how == root_plan::mode::add_first) {
        v[static_cast<std::size_t>(rp.rotation_channels.front())] += t.yaw_deg;
      } else if (rp.how == root_plan::mode::solve) {
        std::array<double, 3> angles{};
        Eigen::Matrix3d r = Eigen::Matrix3d::Identity();
        for (std::size_t k = 0; k < 3; ++k) {
          angles[k] = v[static_cast<std::size_t>(rp.rotation_channels[k])];
          r = r * Eigen::AngleAxisd(angles[k] * k_deg, unit(rp.rotation_axes[k])).toRotationMatrix();
        }
        const std::array<double, 3> ref = f == begin ? angles : prev;
        const std::array<double, 3> out =
            solve_tait_bryan_deg(q * r, rp.rotation_axes[0], rp.rotation_axes[1], rp.rotation_axes[2], ref);
        for (std::size_t k = 0; k < 3; ++k) v[static_cast<std::size_t>(rp.rotation_channels[k])] = out[k];
        prev = out;
      }
    }
  }
  return ok_status();
}

}  // namespace dancecut
