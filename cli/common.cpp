#include "common.h"

#include <unistd.h>

#include <iostream>
#include <optional>

#include "options.h"
#include "dancecut/bvh/reader.h"
#include "dancecut/core/format.h"
#include "dancecut/core/atomic_file.h"
#include "dancecut/skeleton/body.h"
#include "dancecut/skeleton/motion_check.h"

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
}  // namespace

void add_global_options(CLI::App& app) {
  app.fallthrough();
  // The reader's Frame Time bounds (1/2000 to 2 s, docs/bvh_format.md).
  add_number(app, "--fps", g_fps_override, {0.5, 2000.0, "fps"},
             "Frame rate of the capture, replacing the header's Frame Time (for files whose header is wrong; every "
             "command, before or after its name)");
}

double apply_fps_override(motion& m) {
  if (!g_fps_override) return 0.0;
  const double header = m.fps();
  if (status s = override_frame_rate(m, *g_fps_override); !s) die_usage(s.error().message);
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
      warnings->push_back("frame rate " + format_significant(m.fps(), 6) + " fps from --fps (the header says " +
                          format_significant(header, 6) + ")");
    }
  }
  for (const std::string& w : prepare_for_analysis(m, analyse, !g_fps_override)) warn(w);
  return m;
}

const char* version_string() { return "0.1.0"; }

}  // namespace dancecut::cli
