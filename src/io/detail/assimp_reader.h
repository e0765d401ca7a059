// The assimp path of read_motion (FBX, glTF 2.0, Collada): see dancecut/io/motion_file.h.
#pragma once

#include <filesystem>

#include "dancecut/core/error.h"
#include "dancecut/io/motion_file.h"
#include "dancecut/skeleton/motion.h"

namespace dancecut::detail {

result<motion> read_with_assimp(const std::filesystem::path& path, const motion_read_options& options,
                                motion_file_info* info);

}  // namespace dancecut::detail
