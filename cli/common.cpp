#include "common.h"

#include <unistd.h>

#include <iostream>
#include <optional>

#include "dancecut/core/atomic_file.h"
#include "dancecut/core/format.h"
#include "dancecut/skeleton/body.h"
#include "dancecut/skeleton/motion_check.h"
#include "options.h"

namespace dancecut::cli {

bool stdout_is_terminal() { return ::isatty(STDOUT_FILENO) == 1; }

void write_output(const std::string& path, const std::function<void(std::ostream&)>& write) {
  const auto body = [&](std::ostream& out) -> status {
    write(out);
    return ok_status();
  };
  if (path.empty() || path == "-") {
    check(write_to_stdout(body));
    return;
  }
  check(write_file_atomically(path, body));
}

namespace {
std::optional<double> g_fps_override;  // --fps; unset = the header's
std::string g_animation;               // --animation; empty = the first
std::string g_model;                   // --model; the PMX of a VMD motion
}  // namespace

void add_global_options(CLI::App& app) {
  app.fallthrough();
  // The reader's Frame Time bounds (1/2000 to 2 s, docs/bvh_format.md).
  add_number(
      app, "--fps", g_fps_override, {0.5, 2000.0, "fps"},
      "Frame rate of the capture, replacing the header's Frame Time (for files whose header is wrong; every "
      "command, before or after its name); for FBX, glTF and Collada the rate the animation is sampled at "
      "(default: its key rate)");
  app.add_option("--animation", g_animation,
                 "FBX, glTF, Collada: the animation to read, by name or 0-based index (default the first; "
                 "`dancecut info` lists them)");
  app.add_option("--model", g_model,
                 "VMD: the PMX model the motion is made for (its bones and rest positions)");
}

double apply_fps_override(motion& m) {
  if (!g_fps_override) return 0.0;
  const double header = m.fps();
  if (status s = override_frame_rate(m, *g_fps_override); !s) die_usage(s.error().message);
  return header;
}

motion_read read_motion_file(const std::string& path, unsigned threads) {
  motion_read r;
  motion_read_options ro;
  ro.threads = threads;
  ro.animation = g_animation;
  ro.model = g_model;
  const motion_format format = motion_format_of(path);
  // A keyed animation is sampled at --fps; a BVH's (and a VMD's) frames are the file's, --fps
  // replaces a BVH's Frame Time after the read.
  if (format != motion_format::bvh && g_fps_override) ro.fps = *g_fps_override;
  r.m = unwrap(dancecut::read_motion(path, ro, &r.file));
  if (format == motion_format::bvh) r.header_fps = apply_fps_override(r.m);
  return r;
}

motion read_motion(const std::string& path, std::vector<std::string>* warnings, bool analyse) {
  motion_read r = read_motion_file(path);
  motion& m = r.m;
  auto warn = [&](const std::string& w) {
    std::cerr << "dancecut: warning: " << path << ": " << w << "\n";
    if (warnings) warnings->push_back(w);
  };
  if (warnings && r.header_fps > 0.0) {
    warnings->push_back("frame rate " + format_significant(m.fps(), 6) + " fps from --fps (the header says " +
                        format_significant(r.header_fps, 6) + ")");
  }
  for (const std::string& w : prepare_for_analysis(m, analyse, !g_fps_override)) warn(w);
  return m;
}

const char* version_string() { return "0.1.0"; }

}  // namespace dancecut::cli
