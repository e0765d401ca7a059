// The one validated parser for the command line's numeric options (issue 10, items 3, 4, 11).
//
// Every number a user types goes through add_number / add_whole: the text must be a whole
// number in C syntax (no locale, no trailing characters, "nan" and "inf" refused), inside the
// option's documented range, checked where it is parsed. A value out of range is an error that
// names the option, the text and the accepted range, exit 2:
//
//   dancecut: error: --max-bpm is '1e9'; expected a number from 40 to 1000 BPM
//
// An option that may be left out ("estimate it") is a std::optional: unset is never spelled as a
// number a user could type (the old --bpm 0 and --start -1 meant "not given").
//
// The range also goes into the option's --help line ("[10 to 1000 BPM]"), so docs/cli.md (which
// is every --help, verbatim) documents every bound.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <CLI/CLI.hpp>

namespace dancecut::cli {

// A closed or half-open interval of accepted values, and its unit for messages.
struct number_range {
  double lo = 0.0;
  double hi = 0.0;
  std::string_view unit;  // "BPM", "s", "beats", ... ("" for a plain number)
  bool lo_open = false;   // lo itself is refused
  bool hi_open = false;   // hi itself is refused
};

// "from 40 to 1000 BPM", "over 0 up to 180 deg", ... as used in messages and --help.
std::string describe(const number_range& r);

// Parses `text` as the value of option `name`; dies (exit 2) naming the option and the range when
// it is not a finite number inside `r`.
double parse_number(std::string_view name, std::string_view text, const number_range& r);
// The same for whole numbers (no fraction, no exponent) in [lo, hi].
std::int64_t parse_whole(std::string_view name, std::string_view text, std::int64_t lo, std::int64_t hi,
                         std::string_view unit);

// Registers a numeric option. For a plain target the current value is its default (shown in
// --help); an optional target stays unset unless the option is given. `name` is CLI11's
// ("--bpm", "-o,--output").
CLI::Option* add_number(CLI::App& cmd, const std::string& name, double& target, number_range r, std::string help);
CLI::Option* add_number(CLI::App& cmd, const std::string& name, std::optional<double>& target, number_range r,
                        std::string help);
CLI::Option* add_whole(CLI::App& cmd, const std::string& name, std::int64_t& target, std::int64_t lo, std::int64_t hi,
                       std::string_view unit, std::string help);
CLI::Option* add_whole(CLI::App& cmd, const std::string& name, std::optional<std::int64_t>& target, std::int64_t lo,
                       std::int64_t hi, std::string_view unit, std::string help);
CLI::Option* add_whole(CLI::App& cmd, const std::string& name, int& target, int lo, int hi, std::string_view unit,
                       std::string help);
CLI::Option* add_whole(CLI::App& cmd, const std::string& name, unsigned& target, unsigned lo, unsigned hi,
                       std::string_view unit, std::string help);
CLI::Option* add_whole(CLI::App& cmd, const std::string& name, std::uint64_t& target, std::uint64_t lo,
                       std::uint64_t hi, std::string_view unit, std::string help);

// A whole-number option that takes one of a few values ("--phrase 4 or 8").
CLI::Option* add_choice(CLI::App& cmd, const std::string& name, int& target, std::vector<int> allowed,
                        std::string_view unit, std::string help);

// The closest of `candidates` to `word` by edit distance (Levenshtein), or "" when none is within
// a third of the word's length (+1): for "unknown subcommand 'frobnicate'; did you mean ...?".
std::string closest_word(std::string_view word, const std::vector<std::string>& candidates);

}  // namespace dancecut::cli
