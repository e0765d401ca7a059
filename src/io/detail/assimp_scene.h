// The assimp scene of a motion (io/motion_export.h describes it), for the exporters and for tests
// that build FBX, glTF and Collada files from a synthetic dance.
#pragma once

#include <assimp/scene.h>

#include <filesystem>
#include <memory>

#include "dancecut/bvh/writer.h"
#include "dancecut/core/error.h"
#include "dancecut/io/motion_file.h"
#include "dancecut/skeleton/motion.h"

namespace dancecut::detail {

// Frames [range.begin, range.end) of `m` as a scene (range checked by the caller). The scene owns
// every node, animation and key it points to.
std::unique_ptr<aiScene> motion_scene(const motion& m, frame_range range);

// Exports `scene` to `path` as `format` (gltf: glb2, fbx: binary FBX, collada), atomically.
status export_scene(const aiScene& scene, const std::filesystem::path& path, motion_format format);

}  // namespace dancecut::detail
