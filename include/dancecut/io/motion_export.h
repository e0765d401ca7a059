// Writing a motion as glTF 2.0 binary (.glb) through assimp's exporter.
//
// The scene written is the motion's skeleton as a node tree (End Sites included, as leaf nodes
// named as in the skeleton), each node's rest transform its OFFSET (no rotation: BVH's rest
// pose), and one animation (named after the motion's file, ticks = frames, `fps` ticks per second)
// with, per joint, a rotation key every frame (its BVH channels composed in file order) and, for
// joints with position channels, a translation key every frame (the root's added to its OFFSET,
// other joints' replacing it on their axes, as forward kinematics does). No mesh and no skin: a
// skeleton-only scene (docs/clips.md says how tools open it). Reading the file back with
// read_motion (io/motion_file.h) gives the same joint positions, within float rounding (assimp
// and glTF store floats). FBX and Collada are refused: assimp 5.2 (Debian 12) cannot read back the
// skeleton animations its own FBX and Collada exporters write, and three.js' FBXLoader reads
// assimp's FBX animation with the wrong duration (docs/clips.md).
#pragma once

#include <filesystem>

#include "dancecut/bvh/writer.h"
#include "dancecut/core/error.h"
#include "dancecut/io/motion_file.h"
#include "dancecut/skeleton/motion.h"

namespace dancecut {

// Writes frames [range.begin, range.end) of `m` to `path` as glTF 2.0 binary (`format` gltf),
// atomically (a temporary file renamed into place). Fails with error_code::usage for any other
// format (bvh: use write_bvh_file; fbx and collada: see above), error_code::range for a bad range,
// error_code::io when assimp's exporter fails or the file cannot be written.
status write_motion_assimp(const std::filesystem::path& path, const motion& m, frame_range range,
                           motion_format format);

}  // namespace dancecut
