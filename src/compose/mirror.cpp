// The left-right mirror image of a dance (include/dancecut/compose/mirror.h).
#include "dancecut/compose/mirror.h"

#include <array>
#include <cmath>
#include <limits>

#include "dancecut/skeleton/euler.h"
#include "dancecut/skeleton/forward_kinematics.h"

namespace dancecut {
namespace {

error mirror_error(std::string message) {
  return make_error(error_code::value, "cannot mirror: " + std::move(message));
}

// The rotation channels of a point, in file order, and their axes.
struct rotation_channels {
  std::array<std::uint32_t, 3> channel{};
  std::array<int, 3> axis{};
  int count = 0;
};

rotation_channels rotations_of(const skeleton& s, std::size_t p) {
  rotation_channels r;
  for (std::uint32_t c = s.channel_begin[p]; c < s.channel_begin[p] + s.channel_count[p]; ++c) {
    if (!is_rotation(s.channels[c])) continue;
    if (r.count < 3) {
      r.channel[static_cast<std::size_t>(r.count)] = c;
      r.axis[static_cast<std::size_t>(r.count)] = channel_axis(s.channels[c]);
    }
    ++r.count;
  }
  return r;
}

bool three_distinct_axes(const rotation_channels& r) {
  return r.count == 3 && r.axis[0] != r.axis[1] && r.axis[1] != r.axis[2] && r.axis[0] != r.axis[2];
}

}  // namespace

result<mirror_map> find_mirror_map(const skeleton& s, const body_roles& roles) {
  if (!roles.has(role::left_hip) || !roles.has(role::right_hip))
    return make_error(error_code::missing, "cannot mirror: the hips are not found (map them with --joints)");
  const std::size_t n = s.num_points();
  std::vector<Eigen::Vector3d> rest(n);
  for (std::size_t p = 0; p < n; ++p) {
    const Eigen::Vector3d off(s.offsets[p][0], s.offsets[p][1], s.offsets[p][2]);
    rest[p] = s.parents[p] < 0 ? off : Eigen::Vector3d(rest[static_cast<std::size_t>(s.parents[p])] + off);
  }
  const Eigen::Vector3d lateral = rest[static_cast<std::size_t>(roles[role::left_hip])] -
                                  rest[static_cast<std::size_t>(roles[role::right_hip])];
  mirror_map out;
  lateral.cwiseAbs().maxCoeff(&out.lateral_axis);
  if (!(std::fabs(lateral[out.lateral_axis]) >= 0.9 * lateral.norm()) || lateral.norm() <= 0.0)
    return mirror_error(
        "the rest pose's hips do not lie along one axis (the skeleton is not symmetric about a plane)");
  const double middle = 0.5 * (rest[static_cast<std::size_t>(roles[role::left_hip])][out.lateral_axis] +
                               rest[static_cast<std::size_t>(roles[role::right_hip])][out.lateral_axis]);
  Eigen::Vector3d lo = rest[0], hi = rest[0];
  for (const Eigen::Vector3d& v : rest) lo = lo.cwiseMin(v), hi = hi.cwiseMax(v);
  const double tolerance = 0.02 * (hi - lo).norm();
  out.partner.assign(n, -1);
  for (std::size_t p = 0; p < n; ++p) {
    Eigen::Vector3d image = rest[p];
    image[out.lateral_axis] = 2.0 * middle - image[out.lateral_axis];
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t q = 0; q < n; ++q) {
      if (s.depth(q) != s.depth(p) || s.end_site[q] != s.end_site[p]) continue;
      const double d = (rest[q] - image).norm();
      if (d < best) best = d, out.partner[p] = static_cast<int>(q);
    }
    if (!(best <= tolerance))
      return mirror_error("point " + s.names[p] + " has no mirror image in the rest pose (the nearest is " +
                          std::to_string(best) + " file units off; the skeleton is not symmetric)");
  }
  for (std::size_t p = 0; p < n; ++p) {
    const auto q = static_cast<std::size_t>(out.partner[p]);
    const int parent = s.parents[p], parent_q = s.parents[q];
    if (out.partner[q] != static_cast<int>(p) || (parent < 0) != (parent_q < 0) ||
        (parent >= 0 && out.partner[static_cast<std::size_t>(parent)] != parent_q))
      return mirror_error("points " + s.names[p] + " and " + s.names[q] +
                          " mirror each other in the rest pose but their parents do not");
    const rotation_channels r = rotations_of(s, p);
    if (r.count > 0 && !three_distinct_axes(r))
      return mirror_error("joint " + s.names[p] + " has " + std::to_string(r.count) +
                          " rotation channels; mirroring solves three distinct axes");
  }
  return out;
}

motion mirror_motion(const motion& m, const mirror_map& map) {
  const skeleton& s = m.skeleton;
  const std::size_t n = s.num_points();
  const int lat = map.lateral_axis;
  Eigen::Matrix3d reflect = Eigen::Matrix3d::Identity();
  reflect(lat, lat) = -1.0;
  motion out = m;
  out.source = m.source + " (mirrored)";
  std::vector<rotation_channels> layout(n);
  for (std::size_t p = 0; p < n; ++p) layout[p] = rotations_of(s, p);
  for (std::size_t f = 0; f < m.num_frames; ++f) {
    const std::span<const double> in = m.frame(f);
    const std::span<double> dst = out.frame(f);
    const std::span<const double> before = f > 0 ? std::span<const double>(out.frame(f - 1)) : in;
    for (std::size_t p = 0; p < n; ++p) {
      if (s.channel_count[p] == 0) continue;
      const auto q = static_cast<std::size_t>(map.partner[p]);
      // Translation: a root's position channels add to its offset, a joint's replace it.
      Eigen::Vector3d t(s.offsets[p][0], s.offsets[p][1], s.offsets[p][2]);
      bool moves = false;
      for (std::uint32_t c = s.channel_begin[p]; c < s.channel_begin[p] + s.channel_count[p]; ++c) {
        if (is_rotation(s.channels[c])) continue;
        const int a = channel_axis(s.channels[c]);
        t[a] = s.parents[p] < 0 ? t[a] + in[c] : in[c];
        moves = true;
      }
      if (moves) {
        const Eigen::Vector3d image = reflect * t;
        for (std::uint32_t c = s.channel_begin[q]; c < s.channel_begin[q] + s.channel_count[q]; ++c) {
          if (is_rotation(s.channels[c])) continue;
          const int a = channel_axis(s.channels[c]);
          dst[c] = s.parents[q] < 0 ? image[a] - s.offsets[q][static_cast<std::size_t>(a)] : image[a];
        }
      }
      const rotation_channels& lq = layout[q];
      if (lq.count == 0) continue;
      const Eigen::Matrix3d r = reflect * local_rotation(s, in, p).toRotationMatrix() * reflect;
      std::array<double, 3> ref{};
      for (std::size_t k = 0; k < 3; ++k) ref[k] = before[lq.channel[k]];
      if (f == 0) ref = {0.0, 0.0, 0.0};
      const std::array<double, 3> e = euler_from_matrix(r, lq.axis[0], lq.axis[1], lq.axis[2], ref);
      for (std::size_t k = 0; k < 3; ++k) dst[lq.channel[k]] = e[k];
    }
  }
  return out;
}

}  // namespace dancecut
