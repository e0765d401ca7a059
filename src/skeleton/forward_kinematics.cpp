#include "dancecut/skeleton/forward_kinematics.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace dancecut {

namespace {
constexpr double k_deg_to_rad = std::numbers::pi / 180.0;

inline Eigen::Quaterniond axis_rotation(int axis, double angle_deg) {
  const double half = 0.5 * angle_deg * k_deg_to_rad;
  const double s = std::sin(half);
  const double c = std::cos(half);
  switch (axis) {
    case 0: return {c, s, 0.0, 0.0};
    case 1: return {c, 0.0, s, 0.0};
    default: return {c, 0.0, 0.0, s};
  }
}
}  // namespace

Eigen::Quaterniond local_rotation(const skeleton& s, std::span<const double> frame, std::size_t point) {
  Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
  const std::size_t b = s.channel_begin[point];
  const std::size_t n = s.channel_count[point];
  for (std::size_t c = 0; c < n; ++c) {
    const channel ch = s.channels[b + c];
    if (is_rotation(ch)) q = q * axis_rotation(channel_axis(ch), frame[b + c]);
  }
  return q;
}

void forward_kinematics_frame(const skeleton& s, std::span<const double> frame, std::span<Eigen::Vector3d> positions,
                              std::span<Eigen::Quaterniond> rotations) {
  const std::size_t n = s.num_points();
  for (std::size_t i = 0; i < n; ++i) {
    Eigen::Vector3d t(s.offsets[i][0], s.offsets[i][1], s.offsets[i][2]);
    Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
    const std::size_t b = s.channel_begin[i];
    const std::size_t nc = s.channel_count[i];
    for (std::size_t c = 0; c < nc; ++c) {
      const channel ch = s.channels[b + c];
      if (is_rotation(ch)) {
        q = q * axis_rotation(channel_axis(ch), frame[b + c]);
      } else if (s.parents[i] < 0) {
        t[channel_axis(ch)] += frame[b + c];  // a root: the channel adds to the OFFSET
      } else {
        t[channel_axis(ch)] = frame[b + c];   // any other joint: the channel is the translation
      }
    }
    const int p = s.parents[i];
    if (p < 0) {
      positions[i] = t;
      rotations[i] = q;
    } else {
      const auto pi = static_cast<std::size_t>(p);
      positions[i] = positions[pi] + rotations[pi] * t;
      rotations[i] = rotations[pi] * q;
    }
  }
}

result<poses> forward_kinematics(const motion& m, const fk_options& options) {
  if (options.first_frame > m.num_frames || (options.first_frame == m.num_frames && m.num_frames > 0)) {
    return make_error(error_code::range, "first frame " + std::to_string(options.first_frame) +
                                             " is past the motion's last frame (" + std::to_string(m.num_frames) +
                                             " frames)");
  }
  poses out;
  out.first_frame = options.first_frame;
  out.num_points = m.skeleton.num_points();
  out.num_frames = std::min(options.num_frames, m.num_frames - options.first_frame);
  out.positions.resize(out.num_frames * out.num_points);
  std::vector<Eigen::Quaterniond> scratch;
  if (options.rotations) {
    out.rotations.resize(out.num_frames * out.num_points);
  } else {
    scratch.resize(out.num_points);
  }
  for (std::size_t f = 0; f < out.num_frames; ++f) {
    std::span<Eigen::Vector3d> pos(out.positions.data() + f * out.num_points, out.num_points);
    std::span<Eigen::Quaterniond> rot = options.rotations
                                            ? std::span<Eigen::Quaterniond>(out.rotations.data() + f * out.num_points,
                                                                            out.num_points)
                                            : std::span<Eigen::Quaterniond>(scratch);
    forward_kinematics_frame(m.skeleton, m.frame(options.first_frame + f), pos, rot);
  }
  return out;
}

}  // namespace dancecut
