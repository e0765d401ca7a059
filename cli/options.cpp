#include "options.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <optional>
#include <vector>

#include "common.h"
#include "dancecut/core/format.h"

namespace dancecut::cli {

namespace {

std::string with_unit(std::string text, std::string_view unit) {
  if (!unit.empty()) {
    text += ' ';
    text += unit;
  }
  return text;
}

// What a message shows of the typed text: at most 40 characters, unprintable bytes as '?'.
std::string shown(std::string_view text) {
  std::string s(text.substr(0, 40));
  for (char& c : s)
    if (static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) > 0x7e) c = '?';
  if (text.size() > 40) s += "...";
  return s;
}

[[noreturn]] void refuse(std::string_view name, std::string_view text, const std::string& expected) {
  die_usage(std::string(name) + " is '" + shown(text) + "'; expected " + expected);
}

// The long name CLI11 reports for an option registered as "-o,--output".
std::string long_name(const std::string& spec) {
  const auto comma = spec.rfind(',');
  return comma == std::string::npos ? spec : spec.substr(comma + 1);
}

std::string whole_range(std::int64_t lo, std::int64_t hi, std::string_view unit) {
  if (hi == std::numeric_limits<std::int64_t>::max()) return with_unit(std::to_string(lo) + " or more", unit);
  return with_unit("from " + std::to_string(lo) + " to " + std::to_string(hi), unit);
}

std::string help_with(std::string help, const std::string& range) { return help + " [" + range + "]"; }

}  // namespace

std::string describe(const number_range& r) {
  std::string s;
  if (r.lo_open) s = "over " + format_number(r.lo) + (r.hi_open ? " and under " : " up to ");
  else s = "from " + format_number(r.lo) + (r.hi_open ? " to under " : " to ");
  s += format_number(r.hi);
  return with_unit(s, r.unit);
}

namespace {
// `text` without one leading '+' (from_chars takes none), or nullopt for "+-1", "++1" or "".
std::optional<std::string_view> unsigned_text(std::string_view text) {
  std::string_view t = text;
  if (!t.empty() && t.front() == '+') {
    t.remove_prefix(1);
    if (!t.empty() && (t.front() == '+' || t.front() == '-')) return std::nullopt;
  }
  if (t.empty()) return std::nullopt;
  return t;
}
}  // namespace

double parse_number(std::string_view name, std::string_view text, const number_range& r) {
  const std::optional<std::string_view> t = unsigned_text(text);
  double v = 0.0;
  const auto res = t ? std::from_chars(t->data(), t->data() + t->size(), v, std::chars_format::general)
                     : std::from_chars_result{text.data(), std::errc::invalid_argument};
  if (!t || res.ec == std::errc::invalid_argument || res.ptr != t->data() + t->size())
    refuse(name, text, "a number " + describe(r));
  // Out of a double's range ("1e999") or not finite ("nan", "inf") is outside every range.
  if (res.ec == std::errc::result_out_of_range || !std::isfinite(v)) refuse(name, text, "a finite number " + describe(r));
  const bool low_ok = r.lo_open ? v > r.lo : v >= r.lo;
  const bool high_ok = r.hi_open ? v < r.hi : v <= r.hi;
  if (!low_ok || !high_ok) refuse(name, text, "a number " + describe(r));
  return v;
}

std::int64_t parse_whole(std::string_view name, std::string_view text, std::int64_t lo, std::int64_t hi,
                         std::string_view unit) {
  const std::optional<std::string_view> t = unsigned_text(text);
  std::int64_t v = 0;
  const auto res = t ? std::from_chars(t->data(), t->data() + t->size(), v)
                     : std::from_chars_result{text.data(), std::errc::invalid_argument};
  if (!t || res.ec != std::errc{} || res.ptr != t->data() + t->size() || v < lo || v > hi)
    refuse(name, text, "a whole number " + whole_range(lo, hi, unit));
  return v;
}

CLI::Option* add_number(CLI::App& cmd, const std::string& name, double& target, number_range r, std::string help) {
  const std::string option = long_name(name);
  auto* o = cmd.add_option_function<std::string>(
      name, [&target, option, r](const std::string& text) { target = parse_number(option, text, r); },
      help_with(std::move(help), describe(r)));
  return o->type_name("FLOAT")->default_str(format_number(target));
}

CLI::Option* add_number(CLI::App& cmd, const std::string& name, std::optional<double>& target, number_range r,
                        std::string help) {
  const std::string option = long_name(name);
  auto* o = cmd.add_option_function<std::string>(
      name, [&target, option, r](const std::string& text) { target = parse_number(option, text, r); },
      help_with(std::move(help), describe(r)));
  return o->type_name("FLOAT");
}

CLI::Option* add_whole(CLI::App& cmd, const std::string& name, std::int64_t& target, std::int64_t lo, std::int64_t hi,
                       std::string_view unit, std::string help) {
  const std::string option = long_name(name);
  const std::string u(unit);
  auto* o = cmd.add_option_function<std::string>(
      name, [&target, option, lo, hi, u](const std::string& text) { target = parse_whole(option, text, lo, hi, u); },
      help_with(std::move(help), whole_range(lo, hi, unit)));
  return o->type_name("INT")->default_str(std::to_string(target));
}

CLI::Option* add_whole(CLI::App& cmd, const std::string& name, std::optional<std::int64_t>& target, std::int64_t lo,
                       std::int64_t hi, std::string_view unit, std::string help) {
  const std::string option = long_name(name);
  const std::string u(unit);
  auto* o = cmd.add_option_function<std::string>(
      name, [&target, option, lo, hi, u](const std::string& text) { target = parse_whole(option, text, lo, hi, u); },
      help_with(std::move(help), whole_range(lo, hi, unit)));
  return o->type_name("INT");
}

CLI::Option* add_whole(CLI::App& cmd, const std::string& name, int& target, int lo, int hi, std::string_view unit,
                       std::string help) {
  const std::string option = long_name(name);
  const std::string u(unit);
  auto* o = cmd.add_option_function<std::string>(
      name,
      [&target, option, lo, hi, u](const std::string& text) { target = static_cast<int>(parse_whole(option, text, lo, hi, u)); },
      help_with(std::move(help), whole_range(lo, hi, unit)));
  return o->type_name("INT")->default_str(std::to_string(target));
}

CLI::Option* add_whole(CLI::App& cmd, const std::string& name, unsigned& target, unsigned lo, unsigned hi,
                       std::string_view unit, std::string help) {
  const std::string option = long_name(name);
  const std::string u(unit);
  auto* o = cmd.add_option_function<std::string>(
      name,
      [&target, option, lo, hi, u](const std::string& text) {
        target = static_cast<unsigned>(parse_whole(option, text, lo, hi, u));
      },
      help_with(std::move(help), whole_range(lo, hi, unit)));
  return o->type_name("INT")->default_str(std::to_string(target));
}

CLI::Option* add_whole(CLI::App& cmd, const std::string& name, std::uint64_t& target, std::uint64_t lo,
                       std::uint64_t hi, std::string_view unit, std::string help) {
  const std::string option = long_name(name);
  const std::string range = with_unit("from " + std::to_string(lo) + " to " + std::to_string(hi), unit);
  auto* o = cmd.add_option_function<std::string>(
      name,
      [&target, option, lo, hi, range](const std::string& text) {
        const std::optional<std::string_view> t = unsigned_text(text);
        std::uint64_t v = 0;
        const auto res = t ? std::from_chars(t->data(), t->data() + t->size(), v)
                           : std::from_chars_result{text.data(), std::errc::invalid_argument};
        if (!t || res.ec != std::errc{} || res.ptr != t->data() + t->size() || v < lo || v > hi)
          refuse(option, text, "a whole number " + range);
        target = v;
      },
      help_with(std::move(help), range));
  return o->type_name("INT")->default_str(std::to_string(target));
}

CLI::Option* add_choice(CLI::App& cmd, const std::string& name, int& target, std::vector<int> allowed,
                        std::string_view unit, std::string help) {
  const std::string option = long_name(name);
  std::string range;
  for (std::size_t i = 0; i < allowed.size(); ++i)
    range += (i == 0 ? "" : i + 1 == allowed.size() ? " or " : ", ") + std::to_string(allowed[i]);
  range = with_unit(range, unit);
  const auto [lo, hi] = std::minmax_element(allowed.begin(), allowed.end());
  const std::int64_t low = *lo, high = *hi;
  auto* o = cmd.add_option_function<std::string>(
      name,
      [&target, option, allowed, range, low, high](const std::string& text) {
        const std::int64_t v = parse_whole(option, text, std::numeric_limits<std::int64_t>::min(),
                                           std::numeric_limits<std::int64_t>::max(), "");
        if (v < low || v > high || std::find(allowed.begin(), allowed.end(), static_cast<int>(v)) == allowed.end())
          refuse(option, text, range);
        target = static_cast<int>(v);
      },
      help_with(std::move(help), range));
  return o->type_name("INT")->default_str(std::to_string(target));
}

std::string closest_word(std::string_view word, const std::vector<std::string>& candidates) {
  std::string best;
  std::size_t best_d = word.size() / 3 + 2;  // accept distances up to a third of the word, plus one
  for (const std::string& c : candidates) {
    // Levenshtein distance, one row at a time.
    std::vector<std::size_t> row(c.size() + 1);
    for (std::size_t j = 0; j <= c.size(); ++j) row[j] = j;
    for (std::size_t i = 1; i <= word.size(); ++i) {
      std::size_t diag = row[0];
      row[0] = i;
      for (std::size_t j = 1; j <= c.size(); ++j) {
        const std::size_t up = row[j];
        row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (word[i - 1] == c[j - 1] ? 0u : 1u)});
        diag = up;
      }
    }
    // A word that starts a command ("seg" for segment) is close too.
    const bool prefix = word.size() >= 2 && c.compare(0, word.size(), word) == 0;
    const std::size_t d = prefix ? 1 : row[c.size()];
    if (d < best_d) {
      best_d = d;
      best = c;
    }
  }
  return best;
}

}  // namespace dancecut::cli
