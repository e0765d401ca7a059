#include "dancecut/skeleton/forward_kinematics.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>
#include <thread>
#include <vector>

namespace dancecut {

namespace {
constexpr double k_deg_to_rad = std::numbers::pi / 180.0;

// q * (rotation by angle_deg about one axis), written out: 16 multiplications fewer than the
// general product, and nothing at all for a zero angle (common: CMU's finger channels, T-poses).
inline void rotate_about(Eigen::Quaterniond& q, int axis, double angle_deg) {
  if (angle_deg == 0.0) return;
  const double half = 0.5 * angle_deg * k_deg_to_rad;
  const double s = std::sin(half);
  const double c = std::cos(half);
  const double w = q.w(), x = q.x(), y = q.y(), z = q.z();
  switch (axis) {
    case 0: q = Eigen::Quaterniond(w * c - x * s, x * c + w * s, y * c + z * s, z * c - y * s); break;
    case 1: q = Eigen::Quaterniond(w * c - y * s, x * c - z * s, y * c + w * s, z * c + x * s); break;
    default: q = Eigen::Quaterniond(w * c - z * s, x * c + y * s, y * c - x * s, z * c + w * s); break;
  }
}

}  // namespace

Eigen::Quaterniond local_rotation(const skeleton& s, std::span<const double> frame, std::size_t point) {
  Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
  const std::size_t b = s.channel_begin[point];
  const std::size_t n = s.channel_count[point];
  for (std::size_t c = 0; c < n; ++c) {
    const channel ch = s.channels[b + c];
    if (is_rotation(ch)) rotate_about(q, channel_axis(ch), frame[b + c]);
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
        rotate_about(q, channel_axis(ch), frame[b + c]);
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
  // Frames are independent: long ranges are split over the cores (results are identical).
  auto run = [&](std::size_t begin, std::size_t end, std::vector<Eigen::Quaterniond>& own) {
    for (std::size_t f = begin; f < end; ++f) {
      std::span<Eigen::Vector3d> pos(out.positions.data() + f * out.num_points, out.num_points);
      std::span<Eigen::Quaterniond> rot = options.rotations
                                              ? std::span<Eigen::Quaterniond>(out.rotations.data() + f * out.num_points,
                                                                              out.num_points)
                                              : std::span<Eigen::Quaterniond>(own);
      forward_kinematics_frame(m.skeleton, m.frame(options.first_frame + f), pos, rot);
    }
  };
  constexpr std::size_t k_min_frames_per_thread = 2048;
  const std::size_t cores = std::max(1u, std::thread::hardware_concurrency());
  const std::size_t threads = std::clamp<std::size_t>(out.num_frames / k_min_frames_per_thread, 1, std::min<std::size_t>(cores, 16));
  if (threads == 1) {
    run(0, out.num_frames, scratch);
    return out;
  }
  std::vector<std::vector<Eigen::Quaterniond>> scratches(threads, scratch);
  std::vector<std::thread> pool;
  for (std::size_t t = 1; t < threads; ++t) {
    pool.emplace_back(run, out.num_frames * t / threads, out.num_frames * (t + 1) / threads, std::ref(scratches[t]));
  }
  run(0, out.num_frames / threads, scratches[0]);
  for (auto& th : pool) th.join();
  return out;
}

}  // namespace dancecut
