// Internal: the one forward-kinematics pass an analysis of a take makes (analysed_motion.h).
// Not part of the public API: features and tempo read it through analyse_motion.
#pragma once

#include <Eigen/Geometry>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <new>
#include <span>
#include <utility>
#include <vector>

#include "dancecut/skeleton/motion.h"

namespace dancecut::detail {

// A std::allocator whose value-initialisation (resize) leaves the values unset, for arrays that are
// written in full right after: their fresh pages are then first touched by the threads that fill
// them, instead of all zeroed first by one.
template <class T>
struct uninitialized_allocator : std::allocator<T> {
  template <class U>
  struct rebind {
    using other = uninitialized_allocator<U>;
  };
  uninitialized_allocator() = default;
  template <class U>
  uninitialized_allocator(const uninitialized_allocator<U>&) noexcept {}
  template <class U>
  void construct(U* p) noexcept {
    ::new (static_cast<void*>(p)) U;
  }
  template <class U, class... A>
  void construct(U* p, A&&... args) {
    ::new (static_cast<void*>(p)) U(std::forward<A>(args)...);
  }
};

// World positions of a set of points over frames [first_frame, first_frame + num_frames), one
// array per point and axis (the layout the per-axis smoothing and differencing read), the world
// orientation of one point (the hips: the body frame of the wrists), and the Weight Effort between
// consecutive frames (Shiratori et al. 2006: the sum over the joints of weight_effort_joints of
// their local rotation angle per second, features/weight_effort.h).
struct pose_pass {
  std::size_t first_frame = 0;
  std::size_t num_frames = 0;
  std::vector<std::int32_t> slot;  // per skeleton point: its index among the stored points, or -1
  std::vector<double, uninitialized_allocator<double>> xyz;  // (slot * 3 + axis) * num_frames + frame
  std::vector<Eigen::Quaterniond> body_rotation;             // per frame (empty when no body point was asked)
  std::vector<double> forward_effort;                        // num_frames - 1 values: frame i to i + 1, rad/s
  std::vector<double> forward_root_turn;  // the same for the roots' own rotation (the body turning), rad/s

  bool has(std::size_t point) const { return point < slot.size() && slot[point] >= 0; }
  // Axis `a` of point `point` over the pass's frames (the point must be stored).
  std::span<const double> axis(std::size_t point, int a) const {
    const auto s = static_cast<std::size_t>(slot[point]);
    return {xyz.data() + (s * 3 + static_cast<std::size_t>(a)) * num_frames, num_frames};
  }
  Eigen::Vector3d position(std::size_t point, std::size_t frame) const {
    const auto s = static_cast<std::size_t>(slot[point]) * 3;
    return {xyz[s * num_frames + frame], xyz[(s + 1) * num_frames + frame],
            xyz[(s + 2) * num_frames + frame]};
  }
};

// The joints whose local rotation counts towards the Weight Effort: non-root joints with rotation
// channels (the root's rotation is the whole body's orientation, not a joint angle).
std::vector<std::size_t> weight_effort_joints(const skeleton& s);

// Runs forward kinematics once over frames [first_frame, num_frames) of `m`, storing the world
// positions of the points flagged in `store` (any point; their ancestors are posed too), the world
// orientation of `body_point` (when < num_points) and the Weight Effort. Long takes use two threads
// (results are the same as one).
pose_pass run_pose_pass(const motion& m, std::span<const std::uint8_t> store, std::size_t body_point,
                        std::size_t first_frame);

}  // namespace dancecut::detail
