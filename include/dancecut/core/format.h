// Numbers as text: the one home of double -> text in dancecut. Every writer (features CSV,
// segment reports, clip index, plot labels, the BVH writer) and every message goes through these
// functions, so a number is never cut short, never overflows a buffer and never prints memory
// that was not written.
//
// Built on std::to_chars (C++17 [charconv]), which is exact and locale-independent: the shortest
// form reads back as exactly the same double (round trip), and the fixed and significant forms
// round correctly. The text of one number is at most k_max_number_chars characters, whatever the
// value: magnitudes of 1e15 and over are not written in fixed notation (a CSV cell of 1e300 at
// 4 decimals would be 305 characters of which only 17 mean anything) but in the shortest form,
// "1e+300".
//
// Numbers that are not finite (NaN, +-Inf) follow an explicit policy chosen by the caller:
//   non_finite::word   "nan", "inf", "-inf" (messages, text reports)
//   non_finite::empty  nothing at all (a CSV cell: every cell is a number or empty)
// JSON writers keep nlohmann::json's own number output (shortest round-trip, null when not
// finite), which is the same text for finite values.
#pragma once

#include <cstddef>
#include <string>

namespace dancecut {

enum class non_finite {
  word,   // "nan", "inf" or "-inf"
  empty,  // no text
};

// The longest text any function below writes for one number.
inline constexpr std::size_t k_max_number_chars = 40;

// The shortest text that reads back as exactly `v` ("0.1", "1e+70", "12345.678").
std::string format_number(double v, non_finite policy = non_finite::word);
void append_number(std::string& out, double v, non_finite policy = non_finite::word);

// `v` with `decimals` digits after the point, correctly rounded ("12.340" for 12.34 at 3). The
// decimals are clamped to 0..17. |v| >= 1e15 is written in the shortest form instead (see the
// file comment). A value that rounds to zero is written without a minus sign ("0.000").
std::string format_fixed(double v, int decimals, non_finite policy = non_finite::word);
void append_fixed(std::string& out, double v, int decimals, non_finite policy = non_finite::word);

// `v` rounded to `digits` significant digits (clamped to 1..17), in the shorter of fixed and
// scientific notation, trailing zeros dropped: printf's "%.*g" without its buffer ("0.25",
// "1.5e+07").
std::string format_significant(double v, int digits, non_finite policy = non_finite::word);

}  // namespace dancecut
