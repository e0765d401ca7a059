#include "dancecut/core/content_hash.h"

#include <cstdint>
#include <fstream>

namespace dancecut {

namespace {

constexpr std::uint64_t k_fnv_offset = 0xcbf29ce484222325ull;  // FNV-1a 64-bit offset basis
constexpr std::uint64_t k_fnv_prime = 0x100000001b3ull;        // FNV-1a 64-bit prime

std::uint64_t fnv1a(std::uint64_t h, std::string_view bytes) {
  for (const char c : bytes) {
    h ^= static_cast<std::uint8_t>(c);
    h *= k_fnv_prime;
  }
  return h;
}

std::string format_hash(std::uint64_t h) {
  static constexpr char k_hex[] = "0123456789abcdef";
  std::string out = "fnv1a64:";
  for (int shift = 60; shift >= 0; shift -= 4) out += k_hex[(h >> shift) & 0xfu];
  return out;
}

}  // namespace

std::string content_hash(std::string_view bytes) { return format_hash(fnv1a(k_fnv_offset, bytes)); }

std::string_view content_hash_digits(std::string_view hash) {
  const std::size_t colon = hash.find(':');
  return colon == std::string_view::npos ? hash : hash.substr(colon + 1);
}

result<std::string> file_content_hash(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return error{error_code::io, path.string(), 0, 0, "cannot open the file to hash its content"};
  std::uint64_t h = k_fnv_offset;
  char buf[1 << 16];
  while (in) {
    in.read(buf, sizeof buf);
    h = fnv1a(h, std::string_view(buf, static_cast<std::size_t>(in.gcount())));
  }
  if (in.bad())
    return error{error_code::io, path.string(), 0, 0, "reading the file to hash its content failed"};
  return format_hash(h);
}

}  // namespace dancecut
