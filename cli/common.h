// Shared pieces of the dancecut command line: exit codes, error reporting, output helpers.
//
// Each subcommand lives in cli/cmd_<name>.cpp and exposes `void register_<name>(CLI::App&)`,
// called from main.cpp. A command reports an expected failure by throwing command_failed (via
// die() or unwrap()), which main turns into a message on stderr and exit status 2 (1 for
// error_code::internal).
#pragma once

#include <CLI/CLI.hpp>
#include <filesystem>
#include <functional>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include "dancecut/core/error.h"
#include "dancecut/io/motion_file.h"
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
// through): --fps FPS, the capture's frame rate when the header's Frame Time is wrong (BVH) or the
// rate a keyed animation is sampled at (FBX, glTF, Collada); --animation NAME|INDEX, which
// animation of a multi-animation file; --model FILE.pmx, the model a VMD motion is made for.
void add_global_options(CLI::App& app);

// The app-wide options that take a value (main.cpp skips their values when it looks for the command).
inline constexpr const char* k_global_value_options[] = {"--fps", "--animation", "--model"};

// A motion file read by its file type (dancecut/io/motion_file.h) with the app-wide options.
struct motion_read {
  motion m;
  motion_file_info file;    // the format and animations found
  double header_fps = 0.0;  // BVH: the header's rate when --fps replaced it, else 0
};
// Reads `path` with the reader for its file type: a BVH with --fps replacing its Frame Time, a
// keyed animation (FBX, glTF, Collada) sampled at --fps (else its key rate) and --animation
// choosing it, a VMD on --model. No look at the channels or the frame rate (read_motion does that).
motion_read read_motion_file(const std::string& path, unsigned threads = 0);

// How every command reads a motion: read_motion_file, and a look at what the header and channels
// claim (skeleton/motion_check.h): a frame rate that makes the body move faster than a dancer does
// is warned about on stderr; when `analyse` is set, position channels holding world coordinates are
// pinned to their OFFSET (said on stderr). Each warning is also appended to `warnings` when given,
// for the JSON outputs.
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
void register_positions(CLI::App& app);

}  // namespace dancecut::cli
