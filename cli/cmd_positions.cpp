// dancecut positions FILE -o pos.npy [--format npy|csv] [--float32] [--frame-base 0|1]: every
// point's world position every frame, for research (docs/formats/positions.md).
#include <filesystem>
#include <memory>
#include <string>

#include "common.h"
#include "dancecut/core/atomic_file.h"
#include "dancecut/io/positions.h"
#include "dancecut/skeleton/forward_kinematics.h"

namespace dancecut::cli {
namespace {

struct positions_cli {
  std::string path;
  std::string output;
  std::string format;  // npy, csv; empty: from the extension of -o
  bool float32 = false;
  int frame_base = 0;
};

void run_positions(const positions_cli& o) {
  std::string format = o.format;
  if (format.empty()) format = std::filesystem::path(o.output).extension() == ".csv" ? "csv" : "npy";
  if (format != "npy" && format != "csv") die_usage("--format is \"" + format + "\"; expected npy or csv");
  if (o.frame_base != 0 && o.frame_base != 1)
    die_usage("--frame-base is " + std::to_string(o.frame_base) + "; expected 0 or 1");
  if (format == "npy" && (o.output.empty() || o.output == "-")) {
    die_usage("positions --format npy writes a file and its .points.json beside it: give -o FILE.npy");
  }
  const motion m = read_motion(o.path);
  if (m.num_frames == 0) die(make_error(error_code::value, o.path + ": the motion has no frames"));
  const poses p = unwrap(forward_kinematics(m, fk_options{0, m.num_frames, false}));
  if (format == "csv") {
    write_output(o.output, [&](std::ostream& out) { write_positions_csv(out, m, p, o.frame_base); });
    return;
  }
  std::filesystem::path names = o.output;
  names.replace_extension(".points.json");
  check(write_file_atomically(names, positions_points_json(m, p, o.frame_base)));
  check(write_file_atomically(o.output, positions_npy(p, o.float32)));
}

}  // namespace

void register_positions(CLI::App& app) {
  auto o = std::make_shared<positions_cli>();
  auto* sub =
      app.add_subcommand("positions", "Write every joint's world position every frame, as NumPy .npy or CSV");
  sub->add_option("file", o->path, "Motion file: BVH, FBX, glTF, Collada, or VMD with --model")->required();
  sub->add_option(
      "-o,--output", o->output,
      "Output: FILE.npy (frames x points x 3, point names in FILE.points.json beside it) or FILE.csv; "
      "CSV goes to standard output without -o");
  sub->add_option("--format", o->format, "npy or csv (default: from the extension of -o, else npy)");
  sub->add_flag("--float32", o->float32, "npy: 32-bit floats (default 64-bit)");
  sub->add_option("--frame-base", o->frame_base,
                  "Number of the first frame where frame numbers are written: 0 or 1")
      ->default_val(0);
  sub->callback([o] { run_positions(*o); });
}

}  // namespace dancecut::cli
