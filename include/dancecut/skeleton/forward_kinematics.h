// Forward kinematics: world position and orientation of every joint and End Site, every frame.
//
// BVH convention: a point's local transform is a translation, followed by its rotation channels
// composed in the order the file lists them (CHANNELS Zrotation Xrotation Yrotation means
// R = Rz * Rx * Ry, applied to column vectors). World = parent world * local, in one forward pass
// over the depth-first parent array.
//
// The translation is the OFFSET. A root's position channels add to its OFFSET (roots have OFFSET
// 0 in every file we know, where add and replace agree). On any other joint a position channel is
// the translation from the parent along its axis and replaces the OFFSET there: the OFFSET is
// then the rest value. Files with position channels on every joint (Bandai Namco) write the same
// numbers in both, so adding would double every bone (the head lands at 2.8 m); three.js, assimp
// and Blender's importers replace too. See docs/bvh_format.md.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include <Eigen/Geometry>

#include "dancecut/core/error.h"
#include "dancecut/skeleton/motion.h"

namespace dancecut {

// World positions (file units) and orientations of every point for a range of frames.
struct poses {
  std::size_t num_frames = 0;
  std::size_t num_points = 0;
  std::size_t first_frame = 0;                 // motion frame of poses frame 0
  std::vector<Eigen::Vector3d> positions;      // num_frames * num_points, frame-major
  std::vector<Eigen::Quaterniond> rotations;   // same layout; empty if not requested

  const Eigen::Vector3d& position(std::size_t frame, std::size_t point) const {
    return positions[frame * num_points + point];
  }
  const Eigen::Quaterniond& rotation(std::size_t frame, std::size_t point) const {
    return rotations[frame * num_points + point];
  }
};

struct fk_options {
  std::size_t first_frame = 0;
  std::size_t num_frames = static_cast<std::size_t>(-1);  // clamped to the motion's end
  bool rotations = true;                                   // also keep world orientations
};

// Local rotation of point `point` in one frame (rotation channels in file order, degrees).
Eigen::Quaterniond local_rotation(const skeleton& s, std::span<const double> frame, std::size_t point);

// Forward kinematics over a range of frames. Fails (error_code::range) if first_frame is past the end.
result<poses> forward_kinematics(const motion& m, const fk_options& options = {});

// Forward kinematics of one frame into caller-owned arrays of size num_points. Compiles a plan
// (allocates) on every call: loops over frames should build one fk_plan and call fk_plan::run.
void forward_kinematics_frame(const skeleton& s, std::span<const double> frame,
                              std::span<Eigen::Vector3d> positions,
                              std::span<Eigen::Quaterniond> rotations);

// Flags (1 = keep) for the given points and every ancestor of theirs: the points a partial pose
// needs. Indices past the skeleton are ignored.
std::vector<std::uint8_t> points_with_ancestors(const skeleton& s, std::span<const std::size_t> points);

// A forward pass compiled once per skeleton and reused every frame: per point, its parent, OFFSET,
// translation channels and rotation steps (value index and axis), so the per-frame loop decodes no
// channel types. It can be partial, for analyses that need a few points' world positions and
// every joint's local rotation (the Weight Effort): world transforms only for the points flagged
// in `keep` (from points_with_ancestors: a kept point's parent must be kept), and optionally the
// local rotation of every point (identity for points without rotation channels). Each rotation
// channel's half-angle sine and cosine is computed once per frame, vectorised (core/trig.h).
class fk_plan {
 public:
  explicit fk_plan(const skeleton& s);  // every point, world transforms, no locals
  fk_plan(const skeleton& s, std::span<const std::uint8_t> keep, bool with_locals);

  std::size_t num_points() const { return num_points_; }
  std::size_t num_channels() const { return num_channels_; }

  // One frame (num_channels values) into caller arrays of num_points entries (`locals` may be
  // empty when the plan has no locals). Entries of points not kept are left as they were. Shorter
  // spans are a caller bug (asserted).
  void run(std::span<const double> frame, std::span<Eigen::Vector3d> positions, std::span<Eigen::Quaterniond> rotations,
           std::span<Eigen::Quaterniond> locals = {}) const;

 private:
  struct rotation_step {
    std::uint32_t value;  // channel index in the frame
    std::uint8_t i, j, k;  // rotation axis, then the next two cyclically
  };
  struct translation_step {
    std::uint32_t value;
    std::uint8_t axis;
  };
  struct point_plan {
    std::uint32_t point;
    std::int32_t parent;  // -1 for a root
    bool world;           // world transform wanted (else only the local rotation)
    bool root;            // position channels add to the OFFSET (else they replace it)
    Eigen::Vector3d offset;
    std::uint32_t first_rotation, num_rotations;
    std::uint32_t first_translation, num_translations;
  };
  std::size_t num_points_ = 0;
  std::size_t num_channels_ = 0;
  bool with_locals_ = false;
  std::vector<point_plan> points_;
  std::vector<rotation_step> rotations_;
  std::vector<translation_step> translations_;
};

}  // namespace dancecut
