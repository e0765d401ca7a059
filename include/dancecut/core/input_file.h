// Opening the files a command reads, in one place: a folder given where a file is expected is
// refused with a clear message, and every file read is remembered (device and inode) so that the
// atomic writer (atomic_file.h) refuses to replace an input with an output.
//
// Every reader in the library opens its file through read_input_file(), or, when a third-party
// library opens the file itself (libsndfile), calls check_input_file() first.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include "dancecut/core/error.h"

namespace dancecut {

// The whole content of `path`. `expected` names what the file should be, for the messages
// ("a JSON joint mapping"). Fails with error_code::io and `path` as the file when it cannot be
// opened or read, or is a folder ("is a folder, not a file; expected a JSON joint mapping"). On success the
// file is remembered as an input (note_input_file).
result<std::string> read_input_file(const std::filesystem::path& path, std::string_view expected);

// For readers that open the file themselves: fails as read_input_file when `path` does not exist
// or is a folder, else remembers it as an input.
status check_input_file(const std::filesystem::path& path, std::string_view expected);

// Remembers the file open on `fd` (or at `path`) as an input of this process. Thread-safe.
void note_input_file(int fd, const std::filesystem::path& path);

// The input (as it was named when read) that is the same file as `path` (same device and inode,
// so hard links and symbolic links are seen through), if any.
std::optional<std::string> input_file_at(const std::filesystem::path& path);

// Forgets every remembered input: for a long-lived program that means to overwrite a file it read
// earlier.
void forget_input_files();

}  // namespace dancecut
