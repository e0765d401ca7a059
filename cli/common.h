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
#include <vector>

#include <CLI/CLI.hpp>

#include "dancecut/core/error.h"
#include "dancecut/skeleton/motion.h"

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
// As unwrap/check, naming `file` in the message when the library's error names no file (the
// analysis of a motion does not know where the motion came from).
template <class T>
T unwrap_in(result<T> r, const std::string& file) {
  if (r) return std::move(r).value();
  error e = std::move(r).take_error();
  if (e.file.empty()) e.file = file;
  die(std::move(e));
}
inline void check_in(status s, const std::string& file) { (void)unwrap_in(std::move(s), file); }

// True when standard output is a terminal.
bool stdout_is_terminal();

// Writes to `path` atomically, or to standard output when path is empty or "-".
void write_output(const std::string& path, const std::function<void(std::ostream&)>& write);

// Options every command takes (registered on the top-level app; the subcommands let them fall
// through): --fps FPS, the capture's frame rate when the header's Frame Time is wrong.
void add_global_options(CLI::App& app);

// How every command reads a motion: the BVH at `path`, the --fps override applied, and a look at
// what the header and channels claim (skeleton/motion_check.h): a frame rate that makes the body
// move faster than a dancer does is warned about on stderr; when `analyse` is set, position
// channels holding world coordinates are pinned to their OFFSET (said on stderr). Each warning is
// also appended to `warnings` when given, for the JSON outputs.
motion read_motion(const std::string& path, std::vector<std::string>* warnings = nullptr,
                   bool analyse = true);

// Applies --fps to a motion read some other way; returns the header's rate when it was replaced, else 0.
double apply_fps_override(motion& m);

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
void register_score(CLI::App& app);
void register_compose(CLI::App& app);
void register_library_commands(CLI::App& app);  // index, search, library (cmd_index.cpp)

}  // namespace dancecut::cli
