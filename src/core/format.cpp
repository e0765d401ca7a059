#include "dancecut/core/format.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>

namespace dancecut {

namespace {

// Fixed notation is used below this magnitude; at and above it the shortest form is.
constexpr double k_fixed_limit = 1e15;

using buffer = std::array<char, 64>;
static_assert(k_max_number_chars < sizeof(buffer), "a number's text fits the buffer");

bool append_non_finite(std::string& out, double v, non_finite policy) {
  if (std::isfinite(v)) return false;
  if (policy == non_finite::word) out += std::isnan(v) ? "nan" : v < 0.0 ? "-inf" : "inf";
  return true;
}

void append_shortest(std::string& out, double v) {
  buffer buf;
  // The shortest round-trip form of a double is at most 24 characters ("-2.2250738585072014e-308").
  const auto r = std::to_chars(buf.data(), buf.data() + buf.size(), v);
  const char* const end = r.ec == std::errc{} ? r.ptr : buf.data();
  out.append(buf.data(), static_cast<std::size_t>(end - buf.data()));
}

}  // namespace

void append_number(std::string& out, double v, non_finite policy) {
  if (append_non_finite(out, v, policy)) return;
  append_shortest(out, v);
}

std::string format_number(double v, non_finite policy) {
  std::string s;
  append_number(s, v, policy);
  return s;
}

void append_fixed(std::string& out, double v, int decimals, non_finite policy) {
  if (append_non_finite(out, v, policy)) return;
  if (std::abs(v) >= k_fixed_limit) {
    append_shortest(out, v);
    return;
  }
  decimals = std::clamp(decimals, 0, 17);
  buffer buf;
  // At most a sign, 15 integer digits, the point and 17 decimals: 34 characters.
  const auto r = std::to_chars(buf.data(), buf.data() + buf.size(), v, std::chars_format::fixed, decimals);
  if (r.ec != std::errc{}) {  // cannot happen with the bounds above; never append unwritten bytes
    append_shortest(out, v);
    return;
  }
  const char* begin = buf.data();
  const char* const end = r.ptr;
  if (*begin == '-' && std::all_of(begin + 1, end, [](char c) { return c == '0' || c == '.'; })) ++begin;
  out.append(begin, static_cast<std::size_t>(end - begin));
}

std::string format_fixed(double v, int decimals, non_finite policy) {
  std::string s;
  append_fixed(s, v, decimals, policy);
  return s;
}

std::string format_significant(double v, int digits, non_finite policy) {
  std::string s;
  if (append_non_finite(s, v, policy)) return s;
  digits = std::clamp(digits, 1, 17);
  buffer buf;
  const auto r = std::to_chars(buf.data(), buf.data() + buf.size(), v, std::chars_format::general, digits);
  if (r.ec != std::errc{}) {
    append_shortest(s, v);
    return s;
  }
  const char* const end = r.ptr;
  s.append(buf.data(), static_cast<std::size_t>(end - buf.data()));
  return s;
}

}  // namespace dancecut
