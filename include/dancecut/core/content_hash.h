// A take's content hash: what a segments file, a truth file, an annotation page and the unit
// library record about the motion they were made for, so a file made for another take is refused
// (docs/formats/segments-json.md). The hash is of the file's bytes, so two copies of one take agree
// and any change to the file (a frame, a channel, a trim) gives another hash.
//
// Algorithm: XXH3, 64 bits, seed 0 (Yann Collet's xxHash 0.8, https://xxhash.com; the output is
// frozen since 0.8.0), written "xxh3_64:" followed by 16 lowercase hex digits. It is a fingerprint
// against mix-ups, not a cryptographic hash. The name is part of the string, so files written with
// the earlier algorithm, 64-bit FNV-1a ("fnv1a64:", Fowler, Noll and Vo), are still verified:
// content_hash_matches() and content_hash_algorithm() read either. XXH3 reads a 10-minute take in
// about 1 ms where FNV-1a took 25 ms of a core (docs/performance.md).
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

#include "dancecut/core/error.h"

namespace dancecut {

enum class hash_algorithm {
  xxh3_64,  // what this version writes
  fnv1a64,  // what versions up to 2026-12-18 wrote; still read
};

// The algorithm a content hash names by its prefix ("xxh3_64:", "fnv1a64:"); xxh3_64 for a hash
// without a name or with a name this version does not know (its comparison then fails).
hash_algorithm content_hash_algorithm(std::string_view hash);

// The algorithm's name as written before the colon: "xxh3_64", "fnv1a64".
std::string_view hash_algorithm_name(hash_algorithm a);

// "<name>:" + 16 hex digits of the 64-bit hash of `bytes`.
std::string content_hash(std::string_view bytes, hash_algorithm a = hash_algorithm::xxh3_64);

// The digits of a content hash, without its algorithm name: what the unit library stores
// (library/library_db.h). A string without a name is returned whole.
std::string_view content_hash_digits(std::string_view hash);

// Whether `recorded`, a content hash written by any dancecut version, is the hash of `bytes`: a
// named hash is recomputed with the algorithm it names; digits alone (the library's column) match
// when they are either algorithm's digits.
bool content_hash_matches(std::string_view recorded, std::string_view bytes);

// The content hash of the file at `path` (error_code::io when it cannot be read).
result<std::string> file_content_hash(const std::filesystem::path& path,
                                      hash_algorithm a = hash_algorithm::xxh3_64);

}  // namespace dancecut
