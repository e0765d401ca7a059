#include "common.h"

#include <unistd.h>

#include <iostream>

#include "dancecut/bvh/reader.h"
#include "dancecut/core/atomic_file.h"
#include "dancecut/skeleton/body.h"
#include "dancecut/skeleton/motion_check.h"

namespace dancecut::cli {

bool stdout_is_terminal() { return ::isatty(STDOUT_FILENO) == 1; }

void write_output(const std::string& path, const std::function<void(std::ostream&)>& write) {
  if (path.empty() || path == "-") {
    write(std::cout);
    std::cout.flush();
    return;
  }
  check(write_file_atomically(path, [&](std::ostream& out) -> status {
    write(out);
    return ok_status();
  }));
}

namespace {
double g_fps_override = 0.0;  // --fps; 0 = the header's
}  // namespace

void add_global_options(CLI::App& app) {
  app.fallthrough();
  app.add_option(
      "--fps", g_fps_override,
      "Frame rate of the capture in frames per second, replacing the header's Frame Time (for files whose "
      "header is wrong; every command)");
}

double apply_fps_override(motion& m) {
  if (g_fps_override == 0.0) return 0.0;
  const double header = m.fps();
  if (status s = override_frame_rate(m, g_fps_override); !s) die_usage(s.error().message);
  return header;
}

motion read_motion(const std::string& path, std::vector<std::string>* warnings, bool analyse) {
  motion m = unwrap(read_bvh_file(path));
  auto warn = [&](const std::string& w) {
    std::cerr << "dancecut: warning: " << path << ": " << w << "\n";
    if (warnings) warnings->push_back(w);
  };
  if (const double header = apply_fps_override(m); header > 0.0) {
    if (warnings) {
      warnings->push_back("frame rate " + std::to_string(m.fps()) + " fps from --fps (the header says " +
                          std::to_string(header) + ")");
    }
  }
  const body_roles roles = find_body_roles(m);
  const body_measures body = measure_body(m, roles);
  if (analyse) {
    const channel_report ch = inspect_channels(m, body.height);
    if (ch.world > 0) {
      pin_world_position_channels(m, ch);
      warn(std::to_string(ch.world) +
           " joint(s) have position channels holding world coordinates: ignored, the OFFSETs "
           "are used so the bones keep their rest lengths");
    }
  }
  if (g_fps_override == 0.0) {
    const frame_rate_check fr = check_frame_rate(m, roles, body);
    if (fr.suspicious) warn(fr.message);
  }
  return m;
}

const char* version_string() { return "0.1.0"; }

}  // namespace dancecut::cli
