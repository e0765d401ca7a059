#include "dancecut/core/content_hash.h"

#include <xxhash.h>

#include <cstdint>
#include <fstream>
#include <memory>
#include <vector>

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

std::string format_hash(hash_algorithm a, std::uint64_t h) {
  static constexpr char k_hex[] = "0123456789abcdef";
  std::string out(hash_algorithm_name(a));
  out += ':';
  for (int shift = 60; shift >= 0; shift -= 4) out += k_hex[(h >> shift) & 0xfu];
  return out;
}

// One running hash of either algorithm, fed in pieces (a file is read in blocks).
class running_hash {
 public:
  explicit running_hash(hash_algorithm a) : a_(a) {
    if (a_ == hash_algorithm::xxh3_64) {
      state_.reset(XXH3_createState());
      if (state_) XXH3_64bits_reset(state_.get());
    }
  }
  bool ok() const { return a_ != hash_algorithm::xxh3_64 || state_ != nullptr; }
  void update(std::string_view bytes) {
    if (a_ == hash_algorithm::fnv1a64)
      fnv_ = fnv1a(fnv_, bytes);
    else
      XXH3_64bits_update(state_.get(), bytes.data(), bytes.size());
  }
  std::string text() const {
    return format_hash(a_, a_ == hash_algorithm::fnv1a64 ? fnv_ : XXH3_64bits_digest(state_.get()));
  }

 private:
  struct free_state {
    void operator()(XXH3_state_t* s) const { XXH3_freeState(s); }
  };
  hash_algorithm a_;
  std::uint64_t fnv_ = k_fnv_offset;
  std::unique_ptr<XXH3_state_t, free_state> state_;
};

}  // namespace

std::string_view hash_algorithm_name(hash_algorithm a) {
  return a == hash_algorithm::fnv1a64 ? "fnv1a64" : "xxh3_64";
}

hash_algorithm content_hash_algorithm(std::string_view hash) {
  const std::size_t colon = hash.find(':');
  if (colon != std::string_view::npos &&
      hash.substr(0, colon) == hash_algorithm_name(hash_algorithm::fnv1a64))
    return hash_algorithm::fnv1a64;
  return hash_algorithm::xxh3_64;
}

std::string content_hash(std::string_view bytes, hash_algorithm a) {
  if (a == hash_algorithm::fnv1a64) return format_hash(a, fnv1a(k_fnv_offset, bytes));
  return format_hash(a, XXH3_64bits(bytes.data(), bytes.size()));
}

std::string_view content_hash_digits(std::string_view hash) {
  const std::size_t colon = hash.find(':');
  return colon == std::string_view::npos ? hash : hash.substr(colon + 1);
}

bool content_hash_matches(std::string_view recorded, std::string_view bytes) {
  if (recorded.find(':') != std::string_view::npos)
    return content_hash(bytes, content_hash_algorithm(recorded)) == recorded;
  for (const hash_algorithm a : {hash_algorithm::xxh3_64, hash_algorithm::fnv1a64})
    if (content_hash_digits(content_hash(bytes, a)) == recorded) return true;
  return false;
}

result<std::string> file_content_hash(const std::filesystem::path& path, hash_algorithm a) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return error{error_code::io, path.string(), 0, 0, "cannot open the file to hash its content"};
  running_hash h(a);
  if (!h.ok()) return error{error_code::io, path.string(), 0, 0, "out of memory for the content hash"};
  std::vector<char> buf(std::size_t{1} << 18);
  while (in) {
    in.read(buf.data(), static_cast<std::streamsize>(buf.size()));
    h.update(std::string_view(buf.data(), static_cast<std::size_t>(in.gcount())));
  }
  if (in.bad())
    return error{error_code::io, path.string(), 0, 0, "reading the file to hash its content failed"};
  return h.text();
}

}  // namespace dancecut
