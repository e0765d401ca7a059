// Writing output files so that no half-written file is ever left behind, and no input or device
// is ever replaced: every file dancecut writes goes through here (a test checks that nothing else
// in src/ or cli/ opens a file for writing).
//
// The rules (docs/design.md, "Outputs are atomic"):
// - A regular file (or a new name) is written to a temporary ".NAME.tmp-dancecut-PID-N-RAND" in
//   the target's folder, which is renamed over the target only when complete. NAME is shortened
//   so the temporary fits the 255-byte name limit, so any name that fits works.
// - A symbolic link to a regular file: the file it points to is replaced; the link stays.
// - A target that exists and is not a regular file (/dev/null, a FIFO, a terminal) is written in
//   place, never replaced. /dev/stdout, /dev/stderr, /dev/fd/N and /proc/self/fd/N write to that
//   descriptor.
// - A folder as the target, or a target that is the same file (device and inode) as an input of
//   this process (core/input_file.h), is refused before anything is written.
// - SIGINT, SIGTERM and SIGHUP during a write remove the temporary (then end the process as the
//   signal would). A run killed by SIGKILL leaves its temporary; the next write into that folder
//   removes temporaries of our naming whose process is gone and whose lock is free.
#pragma once

#include <filesystem>
#include <functional>
#include <ostream>
#include <string_view>

#include "dancecut/core/error.h"

namespace dancecut {

// Calls `write(out)` with a stream on a temporary file beside `path`, then flushes, closes and
// renames it to `path` (or writes in place, see above). If `write` returns an error, or any write
// fails, the temporary file is removed, `path` is left as it was, and the error is returned (with
// `path` as its file). Errors: error_code::usage for a folder or an input as the target,
// error_code::io when the folder is missing or not writable, error_code::runtime when the disk is
// full or the system fails the write (the CLI's exit 1).
status write_file_atomically(const std::filesystem::path& path,
                             const std::function<status(std::ostream& out)>& write);

// Convenience: writes `content` atomically.
status write_file_atomically(const std::filesystem::path& path, std::string_view content);

// Calls `write(out)` with a stream on standard output and checks that every byte was written
// (flushed, error state and errno checked): a full disk or a closed reader is error_code::runtime
// ("cannot write to standard output: No space left on device").
status write_to_stdout(const std::function<status(std::ostream& out)>& write);

}  // namespace dancecut
