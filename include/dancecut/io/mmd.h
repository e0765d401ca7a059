// MikuMikuDance: VMD motion on the bones of a PMX model (docs/formats/mmd.md).
//
// A VMD file holds bone key frames (bone name in Shift-JIS, frame number at 30 fps, translation,
// rotation quaternion and four Bezier interpolation curves) and no skeleton; the skeleton (bone
// hierarchy and rest positions) is the PMX model's. read_vmd_motion evaluates the keys at every
// frame from 0 to the last key, 30 fps, with each key's curves, onto the flat BVH-like skeleton:
// every bone a joint (leaves End Sites), OFFSET = its rest position minus its parent's,
// "Zrotation Xrotation Yrotation" channels and, for roots and bones the VMD translates, position
// channels first. MMD is left-handed (X right, Y up, Z away from the camera): positions are read as
// (x, y, -z) and quaternions as (-x, -y, z, w), the conversion three.js' MMDLoader makes, so the
// skeleton is right-handed, Y up, in MMD units (about 8 cm).
//
// What is evaluated: forward kinematics of the bones' own keys. Not evaluated: IK (the leg IK
// bones' keys move only the IK bones themselves, not the legs they drive) and "grant" (付与)
// parents (a bone taking a share of another's rotation or translation). docs/formats/mmd.md says how
// that affects the elbow and toe signals.
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "dancecut/bvh/writer.h"
#include "dancecut/core/error.h"
#include "dancecut/skeleton/motion.h"

namespace dancecut {

// One PMX bone: what the skeleton needs, plus the flags documented as not evaluated.
struct pmx_bone {
  std::string name;                  // local (Japanese) name, UTF-8
  std::string english_name;          // universal name, UTF-8 (often empty)
  std::array<double, 3> position{};  // rest position, model space, as in the file (left-handed)
  int parent = -1;                   // bone index, -1 for none
  std::uint16_t flags = 0;  // PMX bone flags (0x0020 IK, 0x0100 / 0x0200 grant rotation / translation)
  int grant_parent = -1;    // with a grant flag
  double grant_ratio = 0.0;
  int ik_target = -1;         // with the IK flag
  std::vector<int> ik_links;  // with the IK flag
};

// Reads the bones of a PMX 2.0 / 2.1 model (skipping vertices, faces, textures and materials).
// Fails with error_code::syntax on a file that is not PMX or is cut short (what was being read).
result<std::vector<pmx_bone>> read_pmx_bones(const std::filesystem::path& path);

// Writes a PMX 2.0 model with these bones and nothing else (no vertex, face or material): the test
// data of the MMD path. UTF-16LE names.
status write_pmx_bones(const std::filesystem::path& path, const std::string& model_name,
                       const std::vector<pmx_bone>& bones);

// One VMD bone key frame.
struct vmd_key {
  std::string bone;                              // UTF-8 (from Shift-JIS)
  std::uint32_t frame = 0;                       // at 30 fps
  std::array<float, 3> translation{};            // from the rest position, left-handed
  std::array<float, 4> rotation{0, 0, 0, 1};     // x, y, z, w, left-handed
  std::array<std::uint8_t, 64> interpolation{};  // the curves into this key (X, Y, Z, rotation)
};

struct vmd_motion {
  std::string model_name;  // the model the motion was made for (UTF-8)
  std::vector<vmd_key> keys;
};

result<vmd_motion> read_vmd(const std::filesystem::path& path);
// Writes bone keys (Shift-JIS names, at most 15 bytes each: a longer name is refused).
status write_vmd(const std::filesystem::path& path, const vmd_motion& v);

// The linear curves (every control point on the diagonal) of a key written by dancecut.
std::array<std::uint8_t, 64> vmd_linear_interpolation();

// Evaluates `vmd` at 30 fps on `pmx`'s bones (see the file comment). Keys of bones the model does
// not have are ignored. Fails with error_code::value when no key names a bone of the model.
result<motion> read_vmd_motion(const std::filesystem::path& vmd, const std::filesystem::path& pmx);

// A motion read by read_vmd_motion (or any motion on an MMD skeleton whose OFFSETs are the rest
// bone vectors) as VMD: frames [range.begin, range.end) renumbered from 0, a key per frame for every
// joint (rotation, and translation from the rest for joints with position channels), linear curves.
status write_vmd_clip(const std::filesystem::path& path, const motion& m, frame_range range,
                      const std::string& model_name);

}  // namespace dancecut
