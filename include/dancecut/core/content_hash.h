// A take's content hash: what a segments file, a truth file and an annotation page record about
// the motion they were made for, so a file made for another take is refused (docs/formats/
// segments-json.md). The hash is of the file's bytes, so two copies of one take agree and any
// change to the file (a frame, a channel, a trim) gives another hash.
//
// Algorithm: 64-bit FNV-1a (Fowler, Noll and Vo; http://www.isthe.com/chongo/tech/comp/fnv/),
// written "fnv1a64:" followed by 16 lowercase hex digits. It is a fingerprint against mix-ups, not a
// cryptographic hash. The name is part of the string, so a later algorithm can be told apart.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

#include "dancecut/core/error.h"

namespace dancecut {

// "fnv1a64:" + 16 hex digits of the 64-bit FNV-1a hash of `bytes`.
std::string content_hash(std::string_view bytes);

// The digits of a content hash, without its algorithm name ("fnv1a64:"): what the unit library
// stores (library/library_db.h). A string without a name is returned whole.
std::string_view content_hash_digits(std::string_view hash);

// The content hash of the file at `path` (error_code::io when it cannot be read).
result<std::string> file_content_hash(const std::filesystem::path& path);

}  // namespace dancecut
