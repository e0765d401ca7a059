// Body roles, body measures and the leading reference pose.
//
// Later steps need to know which points are the elbows and toes, how tall the dancer is, which
// axis is up and what unit the file uses, so thresholds can be relative to the body.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "dancecut/core/error.h"
#include "dancecut/skeleton/forward_kinematics.h"
#include "dancecut/skeleton/motion.h"

namespace dancecut {

enum class role : int {
  hips,
  chest,
  neck,
  head,
  left_shoulder,
  left_elbow,
  left_wrist,
  left_hip,
  left_knee,
  left_ankle,
  left_toe,
  left_toe_end,
  right_shoulder,
  right_elbow,
  right_wrist,
  right_hip,
  right_knee,
  right_ankle,
  right_toe,
  right_toe_end,
};
inline constexpr std::size_t k_num_roles = 20;

// "hips", "left_elbow", ... (the keys of a --joints mapping file).
std::string_view role_name(role r);
// Parses a role name; empty if unknown.
std::optional<role> role_from_name(std::string_view name);

// Which family of joint names the roles came from. Text only at the edges (JSON, `info`): see
// convention_name. docs/conventions.md lists the names of every family.
enum class role_convention : std::uint8_t {
  other,         // no name table matched a limb (roles, if any, come from the structure)
  perfume,       // LeftElbow, LeftWrist, LeftKnee (Perfume Global Site)
  cmu,           // LeftForeArm, LeftUpLeg, LeftToeBase (CMU cgspeed/Motionbuilder conversions)
  cmu_asf,       // lhumerus, lradius, lfemur, ltibia, thorax (CMU's own ASF names)
  bandai_namco,  // LowerArm_L, UpperLeg_L (Bandai Namco Research motion dataset)
  mixamo,        // mixamorig:LeftForeArm, any "prefix:"
  poser_daz,     // hip abdomen chest lShldr lForeArm lThigh lShin (Poser / DAZ, three.js' example)
  iclone,        // CC_Base_L_Forearm (iClone / Character Creator)
  deepmotion,    // l_forearm_JNT, hips_JNT
  unity,         // LeftLowerArm, LeftUpperLeg (Unity Humanoid)
  vrm,           // J_Bip_L_LowerArm (VRM / VRoid)
  mmd,           // 左ひじ, 右足首, 上半身 (MikuMikuDance), or their English names (elbow_L, knee_L)
  rigify,        // DEF-forearm.L, ORG-shin.R, spine.003 (Blender Rigify)
  structure,     // no names: every role found from the tree and the geometry
  mapping,       // a --joints file was given
};
std::string_view convention_name(role_convention c);

// How one role was found.
enum class role_source : std::uint8_t {
  none,        // not found
  mapping,     // the --joints file
  name_table,  // a joint name of a known family
  structure,   // the tree and geometry (see find_body_roles)
};
std::string_view role_source_name(role_source s);

// The point index of every role (-1 where not found), how each was found and how sure that is.
struct body_roles {
  std::array<int, k_num_roles> point{};
  std::array<role_source, k_num_roles> source{};
  // 0..1. Mapping 1; a name 1 when the structure finder agrees or has no opinion, 0.8 when it
  // points elsewhere; structure: the margins of its decisions (docs/conventions.md).
  std::array<double, k_num_roles> confidence{};
  role_convention convention = role_convention::other;
  bool humanoid = false;               // the structure finder found two legs, two arms and a spine
  bool structure_from_motion = false;  // it judged the motion's poses (the rest pose is no standing body)
  bool sides_from_geometry = false;    // the names' left was the body's right: sides swapped to the body
  std::string structure_note;          // what the structure finder found, or why it found no body
  int operator[](role r) const { return point[static_cast<std::size_t>(r)]; }
  bool has(role r) const { return (*this)[r] >= 0; }
  role_source source_of(role r) const { return source[static_cast<std::size_t>(r)]; }
  double confidence_of(role r) const { return confidence[static_cast<std::size_t>(r)]; }
};

// A mapping from role names to joint names (the --joints JSON file: {"left_elbow": "L_Elbow"}).
struct joint_mapping {
  std::vector<std::pair<role, std::string>> entries;
};
result<joint_mapping> read_joint_mapping(const std::filesystem::path& path);

// Finds every role. In order: the mapping (wins), the name tables of every family above
// (compared without case, separators and namespace prefixes such as "mixamorig:", "DEF-",
// "CC_Base_", "J_Bip_", "_JNT"), then a structure finder that fills what the names leave:
// the legs are the longest pair of mirror-image chains, the arms the second, told apart by which
// goes down from the spine joining them; the pelvis is where the legs meet, the chest where the
// arms and the neck leave; knee = the joint between the two longest leg bones, wrist = where the
// fingers branch (else the chain's last joint); twist / share / roll / 捩 bones are skipped; left
// and right come from the body's side (facing from the feet, lateral from the hips). When the
// names put left on the body's right (a mirrored file), the sides follow the body. The skeleton
// overload judges the rest pose only; the motion overload uses up to 32 of the motion's poses
// when the rest pose is no standing body (Bandai Namco). Never fails: missing roles are -1.
body_roles find_body_roles(const skeleton& s, const joint_mapping* mapping = nullptr);
body_roles find_body_roles(const motion& m, const joint_mapping* mapping = nullptr);

// Checks that every joint a mapping names is in the skeleton (by find_body_roles' name matching):
// a --joints entry naming no joint was silently ignored. The error names the first such entry
// and a few of the joints the file has.
status check_joint_mapping(const skeleton& s, const joint_mapping& mapping);

// Checks that `needed` roles are present. The error lists what is missing, the joint names found,
// and how to map them with --joints.
status require_roles(const skeleton& s, const body_roles& roles, std::span<const role> needed);

enum class axis { x, y, z };

// Measures from the rest pose (all channels zero: offsets only).
struct body_measures {
  axis up = axis::y;
  bool from_rest_pose = true;  // false when measured on the motion's poses (see below)
  double height = 0.0;         // head top (or head) above the lowest toe, file units
  double leg_length = 0.0;     // hip -> knee -> ankle, average of both sides, file units
  std::string unit_guess;      // "cm", "m", "inch", "cmu" (CMU's 1/0.45 inch units) or "unknown"
  double unit_to_m = 0.0;      // metres per file unit for the guess (0 when unknown)
};

// Measures the rest pose. Up axis: Y unless the rest pose is clearly taller along Z.
body_measures measure_body(const skeleton& s, const body_roles& roles);

// Measures the rest pose when it is a standing body; otherwise the motion's own poses. Some files'
// rest pose (all channels zero) is no body shape at all: the Bandai Namco bones lie along their
// local X axes and only the rotation channels stand the body up. When the rest pose's head is not
// clearly above its feet, the up axis and height come from forward kinematics of up to 200 frames
// spread over the motion: up is the axis along which the head stands furthest from the feet on
// average, and height the largest head-top-above-lowest-foot-point seen. Leg length stays the bone
// lengths. Prefer this overload wherever the motion is at hand.
body_measures measure_body(const motion& m, const body_roles& roles);

// The leading reference pose: a T-pose (or any pose) held at frame 0 and not repeated, which many
// files carry (every Perfume take does). Detected when frame 0 has all rotations near zero, or
// when frame 0 differs sharply from frame 1 while frames 1.. are continuous.
struct reference_pose {
  bool present = false;
  std::size_t frame = 0;  // the frame holding it (0) when present
  std::string reason;     // why it was detected, or why not
};
reference_pose detect_reference_pose(const motion& m);

}  // namespace dancecut
