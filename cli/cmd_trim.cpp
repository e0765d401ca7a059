// dancecut trim FILE.bvh --from-frame A --to-frame B -o OUT.bvh: frames A..B-1 as a BVH file.
#include <string>

#include "common.h"
#include "dancecut/bvh/writer.h"
#include "dancecut/io/motion_file.h"
#include "motion_input.h"

namespace dancecut::cli {

namespace {
struct trim_options {
  std::string path;
  long long from = 0;
  long long to = -1;
  std::string out;
  motion_read_options read;
};

void run_trim(const trim_options& o) {
  motion m = unwrap(read_motion(o.path, o.read));
  const long long n = static_cast<long long>(m.num_frames);
  const long long to = o.to < 0 ? n : o.to;
  if (o.from < 0 || o.from >= n || to <= o.from || to > n) {
    die(make_error(error_code::range, "cannot trim frames " + std::to_string(o.from) + ".." + std::to_string(to) +
                                          " (B exclusive): " + o.path + " has frames 0.." + std::to_string(n) +
                                          " (exclusive); expected 0 <= A < B <= " + std::to_string(n)));
  }
  check(write_bvh_file(o.out, m, {static_cast<std::size_t>(o.from), static_cast<std::size_t>(to)}));
}
}  // namespace

void register_trim(CLI::App& app) {
  auto o = std::make_shared<trim_options>();
  auto* sub = app.add_subcommand("trim", "Write frames A..B-1 of a BVH file as a new BVH file");
  sub->add_option("file", o->path, "Motion file: BVH, FBX, glTF or Collada")->required();
  add_motion_input_options(*sub, o->read);
  sub->add_option("--from-frame", o->from, "First frame to keep (0-based)")->required();
  sub->add_option("--to-frame", o->to, "Frame after the last one to keep (exclusive; default: the end)");
  sub->add_option("-o,--output", o->out, "Output BVH file (written atomically)")->required();
  sub->callback([o] { run_trim(*o); });
}

}  // namespace dancecut::cli
