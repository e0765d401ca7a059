// Writing output files so that no half-written file is ever left behind: the content goes to a
// temporary file in the same folder, which is renamed over the target only when complete.
#pragma once

#include <filesystem>
#include <functional>
#include <ostream>
#include <string_view>

#include "dancecut/core/error.h"

namespace dancecut {

// Calls `write(out)` with a stream on a temporary file beside `path`, then flushes, closes and
// renames it to `path`. If `write` returns an error, or any write fails, the temporary file is
// removed, `path` is left as it was, and the error is returned (with `path` as its file).
status write_file_atomically(const std::filesystem::path& path,
                             const std::function<status(std::ostream& out)>& write);

// Convenience: writes `content` atomically.
status write_file_atomically(const std::filesystem::path& path, std::string_view content);

}  // namespace dancecut
