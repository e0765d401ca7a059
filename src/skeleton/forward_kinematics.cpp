#include "dancecut/skeleton/forward_kinematics.h"

#include <algorithm>
#include <cassert>
#include <functional>
#include <vector>

#include "dancecut/core/parallel.h"
#include "dancecut/core/trig.h"

namespace dancecut {

namespace {

// q * (rotation about one axis by the angle whose half has sine sn and cosine cs), written out on
// the coefficient array (x, y, z, w): 16 multiplications fewer than the general product and no
// branch on the axis. With i the axis and j, k the next two (cyclically),
// q * (cs, sn e_i) = (w cs - v_i sn; v_i cs + w sn, v_j cs + v_k sn, v_k cs - v_j sn).
// A zero angle (sn = 0, cs = 1) leaves q exactly as it was.
inline void rotate_about(double* q, int i, int j, int k, double sn, double cs) {
  const double w = q[3], vi = q[i], vj = q[j], vk = q[k];
  q[3] = w * cs - vi * sn;
  q[i] = vi * cs + w * sn;
  q[j] = vj * cs + vk * sn;
  q[k] = vk * cs - vj * sn;
}

// Half-angle sines and cosines of one frame: on the stack for the usual skeletons, else in a
// per-thread buffer that grows once (no allocation per frame either way).
class frame_trig {
 public:
  explicit frame_trig(std::span<const double> frame) {
    const std::size_t n = frame.size();
    double* buf = stack_;
    if (n > k_stack) {
      thread_local std::vector<double> heap;
      if (heap.size() < 2 * n) heap.resize(2 * n);
      buf = heap.data();
    }
    sin_ = std::span<double>(buf, n);
    cos_ = std::span<double>(buf + n, n);
    sincos_half_deg(frame, sin_, cos_);
  }
  std::span<const double> sin_half() const { return sin_; }
  std::span<const double> cos_half() const { return cos_; }

 private:
  static constexpr std::size_t k_stack = 256;
  double stack_[2 * k_stack];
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
    if (!is_rotation(ch)) continue;
    const int i = channel_axis(ch);
    rotate_about(q, i, (i + 1) % 3, (i + 2) % 3, sn[c], cs[c]);
  }
  return Eigen::Quaterniond(q[3], q[0], q[1], q[2]);
}

void forward_kinematics_frame(const skeleton& s, std::span<const double> frame, std::span<Eigen::Vector3d> positions,
                              std::span<Eigen::Quaterniond> rotations) {
  fk_plan(s).run(frame, positions, rotations);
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

fk_plan::fk_plan(const skeleton& s) : fk_plan(s, std::vector<std::uint8_t>(s.num_points(), 1), false) {}

fk_plan::fk_plan(const skeleton& s, std::span<const std::uint8_t> keep, bool with_locals)
    : num_points_(s.num_points()), num_channels_(s.num_channels()), with_locals_(with_locals) {
  for (std::size_t p = 0; p < num_points_; ++p) {
    const bool world = p < keep.size() && keep[p] != 0;
    if (!world && !with_locals) continue;
    point_plan pp{};
    pp.point = static_cast<std::uint32_t>(p);
    pp.parent = s.parents[p];
    pp.world = world;
    pp.root = s.parents[p] < 0;
    pp.offset = Eigen::Vector3d(s.offsets[p][0], s.offsets[p][1], s.offsets[p][2]);
    pp.first_rotation = static_cast<std::uint32_t>(rotations_.size());
    pp.first_translation = static_cast<std::uint32_t>(translations_.size());
    for (std::size_t c = 0; c < s.channel_count[p]; ++c) {
      const std::size_t v = s.channel_begin[p] + c;
      const channel ch = s.channels[v];
      const auto axis = static_cast<std::uint8_t>(channel_axis(ch));
      if (is_rotation(ch)) {
        rotations_.push_back({static_cast<std::uint32_t>(v), axis, static_cast<std::uint8_t>((axis + 1) % 3),
                              static_cast<std::uint8_t>((axis + 2) % 3)});
      } else {
        translations_.push_back({static_cast<std::uint32_t>(v), axis});
      }
    }
    pp.num_rotations = static_cast<std::uint32_t>(rotations_.size()) - pp.first_rotation;
    pp.num_translations = static_cast<std::uint32_t>(translations_.size()) - pp.first_translation;
    points_.push_back(pp);
  }
}

void fk_plan::run(std::span<const double> frame, std::span<Eigen::Vector3d> positions,
                  std::span<Eigen::Quaterniond> rotations, std::span<Eigen::Quaterniond> locals) const {
  // The caller's arrays must hold every point (and the frame every channel): a shorter span would
  // be written past its end.
  assert(frame.size() >= num_channels_ && "fk_plan::run: the frame has fewer values than the skeleton's channels");
  assert(positions.size() >= num_points_ && rotations.size() >= num_points_ &&
         "fk_plan::run: positions and rotations need one entry per point");
  assert((locals.empty() || locals.size() >= num_points_) && "fk_plan::run: locals need one entry per point");
  const frame_trig trig(frame.first(num_channels_));
  const double* sn = trig.sin_half().data();
  const double* cs = trig.cos_half().data();
  const bool want_locals = with_locals_ && !locals.empty();
  for (const point_plan& pp : points_) {
    double q[4] = {0.0, 0.0, 0.0, 1.0};  // x, y, z, w: Eigen's coefficient order
    for (std::uint32_t r = pp.first_rotation; r < pp.first_rotation + pp.num_rotations; ++r) {
      const rotation_step& st = rotations_[r];
      rotate_about(q, st.i, st.j, st.k, sn[st.value], cs[st.value]);
    }
    const Eigen::Quaterniond local(q[3], q[0], q[1], q[2]);
    if (want_locals) locals[pp.point] = local;
    if (!pp.world) continue;
    Eigen::Vector3d t = pp.offset;
    for (std::uint32_t k = pp.first_translation; k < pp.first_translation + pp.num_translations; ++k) {
      const translation_step& st = translations_[k];
      // A root's position channels add to its OFFSET; any other joint's replace it (header comment).
      if (pp.root) t[st.axis] += frame[st.value];
      else t[st.axis] = frame[st.value];
    }
    if (pp.parent < 0) {
      positions[pp.point] = t;
      rotations[pp.point] = local;
    } else {
      const auto pi = static_cast<std::size_t>(pp.parent);
      positions[pp.point] = positions[pi] + rotations[pi] * t;
      rotations[pp.point] = rotations[pi] * local;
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
  const fk_plan plan(m.skeleton);
  // Frames are independent: long ranges are split over the cores (results are identical).
  auto run = [&](std::size_t begin, std::size_t end, std::vector<Eigen::Quaterniond>& own) {
    for (std::size_t f = begin; f < end; ++f) {
      std::span<Eigen::Vector3d> pos(out.positions.data() + f * out.num_points, out.num_points);
      std::span<Eigen::Quaterniond> rot = options.rotations
                                              ? std::span<Eigen::Quaterniond>(out.rotations.data() + f * out.num_points,
                                                                              out.num_points)
                                              : std::span<Eigen::Quaterniond>(own);
      plan.run(m.frame(options.first_frame + f), pos, rot);
    }
  };
  constexpr std::size_t k_min_frames_per_thread = 2048;
  const std::size_t threads = std::clamp<std::size_t>(out.num_frames / k_min_frames_per_thread, 1,
                                                      std::min<std::size_t>(available_threads(), 16));
  if (threads == 1) {
    run(0, out.num_frames, scratch);
    return out;
  }
  std::vector<std::vector<Eigen::Quaterniond>> scratches(threads, scratch);
  parallel_for(
      threads,
      [&](std::size_t t) {
        run(out.num_frames * t / threads, out.num_frames * (t + 1) / threads, scratches[t]);
      },
      static_cast<unsigned>(threads));
  return out;
}

}  // namespace dancecut
