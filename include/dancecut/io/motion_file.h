// Reading any supported motion file: one entry point that picks the reader by file type.
//
//   auto m = dancecut::read_motion("dance.fbx", {.animation = "Take 001"});
//
// BVH goes through the BVH reader (bvh/reader.h), unchanged. FBX, glTF 2.0 (.gltf, .glb) and
// Collada (.dae) go through assimp (the Open Asset Import Library, BSD-3-Clause, Debian's
// libassimp-dev), and one of the file's animations is sampled onto the same flat skeleton + frames
// the BVH reader produces, so every analysis takes these files unchanged (docs/formats/motion-files.md):
//
//  - The skeleton is the node tree below the lowest common ancestor of the animated nodes and the
//    meshes' bones; nodes outside it (meshes, cameras, the armature object) are left out, their
//    static transform (rotation, translation, uniform scale) baked into the root. Leaves without
//    children become End Sites named "<parent>_End", as the BVH reader names them.
//  - Every joint's frame is re-expressed world-aligned at the rest pose (the node tree's own
//    transforms): OFFSET = the bone's vector in world space at rest, channel rotation = the rotation
//    from rest. So all channels at 0 is the file's rest pose (usually the T-pose), as in a BVH
//    export, and body measures on the rest pose work.
//  - Joints get "Zrotation Xrotation Yrotation" channels (R = Rz Rx Ry, degrees, each curve
//    unwrapped to stay continuous), the root also "Xposition Yposition Zposition"; any other joint
//    whose translation moves during the animation also gets position channels (they replace its
//    OFFSET, as in BVH). Uniform scale (constant or animated) is folded into the lengths. Positions
//    are in file units (centimetres for Mixamo FBX, metres for glTF).
//  - The animation is sampled every key interval (the smallest gap between keys of the animation,
//    rounded to a whole frame rate when within 0.1 %) or at `fps`, from its first key to its last:
//    translation linear, rotation spherical-linear between keys (assimp's own keys; glTF cubic
//    splines are read by assimp as their key values).
//
// Errors (error_code::value unless said, exit 2 in the CLI): a file assimp cannot read
// (error_code::syntax, assimp's reason), no animation, no skeleton (the animation moves no node),
// several roots (the animated nodes form several separate trees: their names are given), a
// non-uniform or mirroring scale on a skeleton node (which node, which frame), an animation name or
// index that does not exist (error_code::usage, the names listed), an --fps outside 1..1000.
#pragma once

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "dancecut/core/error.h"
#include "dancecut/skeleton/motion.h"

namespace dancecut {

enum class motion_format { bvh, fbx, gltf, collada, vmd };

// "bvh", "fbx", "gltf", "collada", "vmd".
std::string_view motion_format_name(motion_format f);

// The format of a file: by extension (.bvh, .fbx, .gltf, .glb, .dae, .vmd; any case), else by its
// first bytes (glTF binary magic, "Kaydara FBX Binary", an XML file naming COLLADA, "Vocaloid Motion
// Data"), else BVH (the BVH reader then says what it found).
motion_format motion_format_of(const std::filesystem::path& path);

struct motion_read_options {
  // Which animation of a multi-animation file (FBX, glTF, Collada): its exact name, else a 0-based
  // index ("0", "2"); empty = the first. For BVH only "" or "0" is accepted.
  std::string animation;
  // Sample rate in frames per second for keyed animation; 0 = the key rate. BVH files carry
  // their own frame time: a non-zero value is refused for them (error_code::usage).
  double fps = 0.0;
  // Threads for the BVH parser (bvh_read_options::threads).
  unsigned threads = 0;
  // The PMX model a VMD motion is evaluated on (io/mmd.h): required for .vmd, refused otherwise.
  std::string model;
};

// One animation of a file, as listed by `dancecut info`.
struct animation_info {
  std::string name;          // as the file names it (may be empty)
  double duration_s = 0.0;   // first key to last key
  double key_fps = 0.0;      // the key rate found (0 when there is at most one key)
  std::size_t channels = 0;  // animated nodes
};

// What a file holds beyond the motion read from it.
struct motion_file_info {
  motion_format format = motion_format::bvh;
  std::vector<animation_info> animations;  // BVH: one, unnamed
  std::size_t animation = 0;               // the one read
  double sample_fps = 0.0;                 // the rate it was sampled at
};

// Reads `path` with the reader for its format (motion_format_of). A VMD motion is evaluated on
// options.model (read_vmd_motion, io/mmd.h) at its 30 fps: --fps and --animation are refused for it. `info`,
// when given, receives the animations listed and which one was read.
result<motion> read_motion(const std::filesystem::path& path, const motion_read_options& options = {},
                           motion_file_info* info = nullptr);

}  // namespace dancecut
