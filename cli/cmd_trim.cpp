// dancecut trim FILE.bvh --from-frame A --to-frame B -o OUT.bvh: frames A..B-1 as a BVH file.
#include <cstdint>
#include <optional>
#include <string>

#include "common.h"
#include "options.h"
#include "dancecut/bvh/reader.h"
#include "dancecut/bvh/writer.h"

namespace dancecut::cli {

namespace {
struct trim_options {
  std::string path;
  std::int64_t from = 0;
  std::optional<std::int64_t> to;  // default: the end
  std::string out;
};

void run_trim(const trim_options& o) {
  motion m = read_motion(o.path, nullptr, false);
  const auto n = static_cast<std::int64_t>(m.num_frames);
  const std::int64_t to = o.to ? *o.to : n;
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
  sub->add_option("file", o->path, "Motion file: BVH, FBX, glTF, Collada, or VMD with --model")->required();
  constexpr std::int64_t most = std::int64_t{1} << 53;
  add_whole(*sub, "--from-frame", o->from, 0, most, "", "First frame to keep (0-based)")->required();
  add_whole(*sub, "--to-frame", o->to, 1, most, "", "Frame after the last one to keep (exclusive; default: the end)");
  sub->add_option("-o,--output", o->out, "Output BVH file (written atomically)")->required();
  sub->callback([o] { run_trim(*o); });
}

}  // namespace dancecut::cli
