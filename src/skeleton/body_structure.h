// Internal: the structure-based body finder behind find_body_roles (src/skeleton/body.cpp).
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "dancecut/skeleton/body.h"

namespace dancecut::detail {

// World positions of every point, one vector per pose judged.
using pose_set = std::vector<std::vector<Eigen::Vector3d>>;

// The rest pose (every channel zero: offsets only).
pose_set rest_poses(const skeleton& s);
// Up to `max_frames` of the motion's frames, spread evenly, by forward kinematics.
pose_set sampled_poses(const motion& m, std::size_t max_frames);

// Twist, share, roll and helper bones: never a role (CC_Base_L_UpperarmTwist01,
// CC_Base_L_ElbowShareBone, LeftArmRoll, 左腕捩, DAZ lShldrTwist).
bool is_helper_bone(std::string_view name);

struct structure_roles {
  bool humanoid = false;
  bool standing = false;  // the poses show the legs going down from the spine and the head up
  std::array<int, k_num_roles> point{};
  std::array<double, k_num_roles> confidence{};
  std::string note;
};

// Finds the roles from the tree and the geometry of `poses` (see find_body_roles in body.h).
structure_roles find_roles_by_structure(const skeleton& s, const pose_set& poses);

// How much the leg through hip_a/ankle_a/toe_a is on the body's LEFT of the other one, in
// [-1, 1] (1: clearly left, -1: clearly right, 0: cannot tell), averaged over the poses. Up is
// pelvis -> chest; forward is where the feet point (ankle -> toe, across up); left = up x forward
// (right-handed axes, as BVH files are). A point index may be -1 for toe_* (then the ankle's
// first child is used when it is further from the ankle).
double left_side_score(const skeleton& s, const pose_set& poses, int pelvis, int chest, int hip_a, int hip_b,
                       int ankle_a, int ankle_b, int toe_a, int toe_b);

}  // namespace dancecut::detail
