// Shared pieces of the dancecut command line: exit codes, error reporting, output helpers.
//
// Each subcommand lives in cli/cmd_<name>.cpp and exposes `void register_<name>(CLI::App&)`,
// called from main.cpp. A command reports an expected failure by throwing command_failed (via
// die() or unwrap()), which main turns into a message on stderr and exit status 2 (1 for
// error_code::internal).
#pragma once

#include <filesystem>
#include <functional>
#include <ostream>
#include <string>
#include <utility>

#include <CLI/CLI.hpp>

#include "dancecut/core/error.h"

namespace dancecut::cli {

inline constexpr int k_exit_ok = 0;
inline constexpr int k_exit_internal = 1;
inline constexpr int k_exit_bad_input = 2;

struct command_failed {
  error err;
};

[[noreturn]] inline void die(error e) { throw command_failed{std::move(e)}; }
[[noreturn]] inline void die_usage(std::string message) { die(make_error(error_code::usage, std::move(message))); }

template <class T>
T unwrap(result<T> r) {
  if (!r) die(std::move(r).take_error());
  return std::move(r).value();
}
inline void check(status s) {
  if (!s) die(std::move(s).take_error());
}

// True when standard output is a terminal.
bool stdout_is_terminal();

// Writes to `path` atomically, or to standard output when path is empty or "-".
void write_output(const std::string& path, const std::function<void(std::ostream&)>& write);

// The tool's version string.
const char* version_string();

// Subcommand registration (one per cli/cmd_<name>.cpp).
void register_info(CLI::App& app);
void register_trim(CLI::App& app);
void register_segment(CLI::App& app);
void register_features(CLI::App& app);
void register_eval(CLI::App& app);
void register_synth(CLI::App& app);
void register_tempo(CLI::App& app);
void register_view(CLI::App& app);
void register_cut(CLI::App& app);
void register_plot(CLI::App& app);
void register_positions(CLI::App& app);

}  // namespace dancecut::cli
