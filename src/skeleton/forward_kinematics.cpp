#include "dancecut/skeleton/forward_kinematics.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>
#include <thread>
#include <vector>

#include "dancecut/core/trig.h"

namespace dancecut {

namespace {

// q * (rotation about one axis by the angle whose half has sine sn and cosine cs), written out on
// the coefficient array (x, y, z, w): 16 multiplications fewer than the general product and no
// branch on the axis. With i the axis and j, k the next two (cyclically),
// q * (cs, sn e_i) = (w cs - v_i sn; v_i cs + w sn, v_j cs + v_k sn, v_k cs - v_j sn).
// A zero angle (sn = 0, cs = 1) leaves q exactly as it was.
inline void rotate_about(double* q, int axis, double sn, double cs) {
  const int i = axis;
  const int j = i == 2 ? 0 : i + 1;
  const int k = j == 2 ? 0 : j + 1;
  const double w = q[3], vi = q[i], vj = q[j], vk = q[k];
  q[3] = w * cs - vi * sn;
  q[i] = vi * cs + w * sn;
  q[j] = vj * cs + vk * sn;
  q[k] = vk * cs - vj * sn;
}

// Point i's local rotation from the frame's half-angle sines and cosines (indexed by channel).
inline Eigen::Quaterniond local_rotation_of(const skeleton& s, const double* sn, const double* cs, std::size_t i) {
  double q[4] = {0.0, 0.0, 0.0, 1.0};  // x, y, z, w: Eigen's coefficient order
  const std::size_t b = s.channel_begin[i];
  const std::size_t n = s.channel_count[i];
  for (std::size_t c = 0; c < n; ++c) {
    const channel ch = s.channels[b + c];
    if (is_rotation(ch)) rotate_about(q, channel_axis(ch), sn[b + c], cs[b + c]);
  }
  return Eigen::Quaterniond(q[3], q[0], q[1], q[2]);
}

// The translation part of point i's local transform in this frame (file units).
inline Eigen::Vector3d local_translation(const skeleton& s, std::span<const double> frame, std::size_t i) {
  Eigen::Vector3d t(s.offsets[i][0], s.offsets[i][1], s.offsets[i][2]);
  const std::size_t b = s.channel_begin[i];
  const std::size_t nc = s.channel_count[i];
  for (std::size_t c = 0; c < nc; ++c) {
    const channel ch = s.channels[b + c];
    if (is_rotation(ch)) continue;
    if (s.parents[i] < 0) t[channel_axis(ch)] += frame[b + c];  // a root: the channel adds to the OFFSET
    else t[channel_axis(ch)] = frame[b + c];                    // any other joint: the channel is the translation
  }
  return t;
}

inline void compose(const skeleton& s, std::size_t i, const Eigen::Vector3d& t, const Eigen::Quaterniond& q,
                    std::span<Eigen::Vector3d> positions, std::span<Eigen::Quaterniond> rotations) {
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

// Half-angle sines and cosines of one frame, on the stack for the usual skeletons.
class frame_trig {
 public:
  explicit frame_trig(std::span<const double> frame) {
    const std::size_t n = frame.size();
    double* buf = n <= k_stack ? stack_ : (heap_.resize(2 * n), heap_.data());
    sin_ = std::span<double>(buf, n);
    cos_ = std::span<double>(buf + n, n);
    sincos_half_deg(frame, sin_, cos_);
  }
  std::span<const double> sin_half() const { return sin_; }
  std::span<const double> cos_half() const { return cos_; }

 private:
  static constexpr std::size_t k_stack = 256;
  double stack_[2 * k_stack];
  std::vector<double> heap_;
  std::span<double> sin_, cos_;
};

}  // namespace

Eigen::Quaterniond local_rotation(const skeleton& s, std::span<const double> frame, std::size_t point) {
  double sn[8], cs[8];  // a point has at most 6 channels
  const std::size_t b = s.channel_begin[point];
  const std::size_t n = std::min<std::size_t>(s.channel_count[point], 8);
  sincos_half_deg(frame.subspan(b, n), std::span<double>(sn, n), std::span<double>(cs, n));
  double q[4] = {0.0, 0.0, 0.0, 1.0};
  for (std::size_t c = 0; c < n; ++c) {
    const channel ch = s.channels[b + c];
    if (is_rotation(ch)) rotate_about(q, channel_axis(ch), sn[c], cs[c]);
  }
  return Eigen::Quaterniond(q[3], q[0], q[1], q[2]);
}

void forward_kinematics_frame(const skeleton& s, std::span<const double> frame, std::span<Eigen::Vector3d> positions,
                              std::span<Eigen::Quaterniond> rotations) {
  const frame_trig trig(frame);
  const std::size_t n = s.num_points();
  for (std::size_t i = 0; i < n; ++i) {
    compose(s, i, local_translation(s, frame, i),
            local_rotation_of(s, trig.sin_half().data(), trig.cos_half().data(), i), positions, rotations);
  }
}

std::vector<std::uint8_t> points_with_ancestors(const skeleton& s, std::span<const std::size_t> points) {
  std::vector<std::uint8_t> keep(s.num_points(), 0);
  for (std::size_t p : points) {
    for (std::size_t i = p; i < keep.size() && !keep[i];) {
      keep[i] = 1;
      if (s.parents[i] < 0) break;
      i = static_cast<std::size_t>(s.parents[i]);
    }
  }
  return keep;
}

void forward_kinematics_frame(const skeleton& s, std::span<const double> frame, std::span<const std::uint8_t> keep,
                              std::span<Eigen::Vector3d> positions, std::span<Eigen::Quaterniond> rotations,
                              std::span<Eigen::Quaterniond> locals) {
  const frame_trig trig(frame);
  const double* sn = trig.sin_half().data();
  const double* cs = trig.cos_half().data();
  const std::size_t n = s.num_points();
  const bool all_locals = !locals.empty();
  for (std::size_t i = 0; i < n; ++i) {
    if (!keep[i] && !all_locals) continue;
    const Eigen::Quaterniond q = local_rotation_of(s, sn, cs, i);
    if (all_locals) locals[i] = q;
    if (keep[i]) compose(s, i, local_translation(s, frame, i), q, positions, rotations);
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
