#include "dancecut/export/clips.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <system_error>
#include <utility>

#include "core/detail/temp_files.h"
#include "dancecut/core/atomic_file.h"
#include "dancecut/core/input_file.h"
#include "dancecut/core/time.h"
#include "dancecut/io/mmd.h"
#include "dancecut/io/motion_export.h"

namespace dancecut {
namespace {

using json = nlohmann::ordered_json;  // index.json keeps its fields in the documented order

std::string zero_pad(std::size_t v, int width) {
  std::string s = std::to_string(v);
  if (static_cast<int>(s.size()) < width) s.insert(0, static_cast<std::size_t>(width) - s.size(), '0');
  return s;
}

const char* axis_name(axis a) { return a == axis::x ? "x" : (a == axis::y ? "y" : "z"); }

json transform_json(const std::optional<reroot_transform>& t) {
  if (!t) return nullptr;
  return {{"up", axis_name(t->up)},
          {"yaw_deg", t->yaw_deg},
          {"translation", t->translation},
          {"forward_before", t->forward_before}};
}

json cue_list(std::uint32_t cues) {
  json a = json::array();
  for (std::string_view n : cue_names(cues)) a.push_back(std::string(n));
  return a;
}

}  // namespace

std::string clip_file_name(std::size_t number, std::size_t num_clips, std::size_t start_count, std::size_t end_count) {
  const int width = std::max<int>(2, static_cast<int>(std::to_string(num_clips).size()));
  return "seg" + zero_pad(number, width) + "_c" + zero_pad(start_count, 3) + "-c" + zero_pad(end_count, 3) + ".bvh";
}

result<std::vector<clip>> plan_clips(const motion& m, const count_grid& grid, const segmentation& segments,
                                     const clip_options& options) {
  if (m.num_frames == 0) return make_error(error_code::value, m.source + ": the motion has no frames to cut");
  if (options.format != motion_format::bvh && options.format != motion_format::gltf &&
      options.format != motion_format::vmd) {
    return make_error(error_code::usage, "clips are written as bvh or gltf, not " +
                                             std::string(motion_format_name(options.format)) +
                                             " (docs/clips.md says why not FBX)");
  }
  if (std::abs(grid.frame_time_s() - m.frame_time_s) > 1e-12 || grid.num_frames() != m.num_frames) {
    return make_error(error_code::value, m.source + ": the count grid is for " + std::to_string(grid.num_frames()) +
                                             " frames, the motion has " + std::to_string(m.num_frames));
  }
  const reference_pose ref = detect_reference_pose(m);
  if (options.include_reference_pose && !ref.present) {
    return make_error(error_code::usage, m.source + ": --include-reference-pose, but the motion has no leading "
                                                    "reference pose (" + ref.reason + ")");
  }
  const std::int64_t last_frame = static_cast<std::int64_t>(m.num_frames) - 1;
  const std::int64_t lo = ref.present ? static_cast<std::int64_t>(ref.frame) + 1 : 0;
  const auto pad = static_cast<std::int64_t>(std::min<std::size_t>(options.pad_frames, m.num_frames));
  std::vector<clip> out;
  out.reserve(segments.segments.size());
  for (std::size_t i = 0; i < segments.segments.size(); ++i) {
    const segment_span& sp = segments.segments[i];
    if (sp.end_count >= grid.size() || sp.start_count >= sp.end_count || sp.start_frame < 0 ||
        sp.end_frame > last_frame || sp.start_frame > sp.end_frame) {
      return make_error(error_code::value, m.source + ": segment " + std::to_string(i + 1) + " (counts " +
                                               std::to_string(sp.start_count) + "-" + std::to_string(sp.end_count) +
                                               ", frames " + std::to_string(sp.start_frame) + "-" +
                                               std::to_string(sp.end_frame) + ") is empty or outside the motion's " +
                                               std::to_string(m.num_frames) + " frames / " +
                                               std::to_string(grid.size()) + " counts");
    }
    clip c;
    c.number = i + 1;
    c.file_name = clip_file_name(c.number, segments.segments.size(), sp.start_count, sp.end_count);
    if (options.format == motion_format::gltf) c.file_name.replace(c.file_name.size() - 4, 4, ".glb");
    if (options.format == motion_format::vmd) c.file_name.replace(c.file_name.size() - 4, 4, ".vmd");
    c.start_count = sp.start_count;
    c.end_count = sp.end_count;
    c.start_label = grid.label(sp.start_count);
    c.end_label = grid.label(sp.end_count);
    c.segment_first_frame = sp.start_frame;
    c.segment_last_frame = sp.end_frame;
    const std::int64_t begin = sp.start_frame >= lo ? std::max(lo, sp.start_frame - pad) : sp.start_frame;
    const std::int64_t last = std::min(last_frame, sp.end_frame + pad);
    c.source_frames = {static_cast<std::size_t>(begin), static_cast<std::size_t>(last) + 1};
    c.pad_before = static_cast<std::size_t>(sp.start_frame - begin);
    c.pad_after = static_cast<std::size_t>(last - sp.end_frame);
    c.start_s = sp.start_s;
    c.end_s = sp.end_s;
    c.cues = sp.cues;
    for (const boundary& b : segments.boundaries) {
      if (b.count == sp.start_count) c.score = b.score;
    }
    c.has_reference_pose = options.include_reference_pose;
    c.num_frames = (c.source_frames.end - c.source_frames.begin) + (c.has_reference_pose ? 1 : 0);
    out.push_back(std::move(c));
  }
  return out;
}

result<motion> extract_clip(const motion& m, clip& c, const clip_options& options) {
  if (c.source_frames.begin >= c.source_frames.end || c.source_frames.end > m.num_frames) {
    return make_error(error_code::range, m.source + ": clip " + c.file_name + " frames [" +
                                             std::to_string(c.source_frames.begin) + ", " +
                                             std::to_string(c.source_frames.end) + ") are outside the motion");
  }
  motion out;
  out.skeleton = m.skeleton;
  out.frame_time_s = m.frame_time_s;
  out.source = m.source + " [" + c.file_name + "]";
  const std::size_t nc = m.skeleton.num_channels();
  std::size_t ref_frame = 0;
  if (c.has_reference_pose) {
    const reference_pose ref = detect_reference_pose(m);
    if (!ref.present) {
      return make_error(error_code::usage, m.source + ": the clip asks for the reference pose, but the motion has none (" +
                                               ref.reason + ")");
    }
    ref_frame = ref.frame;
    const auto f = m.frame(ref_frame);
    out.values.insert(out.values.end(), f.begin(), f.end());
  }
  const std::size_t first_dance = c.has_reference_pose ? 1 : 0;
  out.values.insert(out.values.end(), m.values.begin() + static_cast<std::ptrdiff_t>(c.source_frames.begin * nc),
                    m.values.begin() + static_cast<std::ptrdiff_t>(c.source_frames.end * nc));
  out.num_frames = out.values.size() / std::max<std::size_t>(nc, 1);
  if (nc == 0) out.num_frames = first_dance + (c.source_frames.end - c.source_frames.begin);
  c.num_frames = out.num_frames;

  if (options.reroot) {
    const body_roles roles = find_body_roles(m, options.joints);
    const axis up = measure_body(m, roles).up;
    auto t = reroot_transform_at(out, first_dance, roles, up);
    if (!t) return t.error();
    if (auto s = apply_reroot(out, *t, first_dance, out.num_frames); !s) return s.error();
    c.reroot = *t;
    if (c.has_reference_pose) {
      auto tr = reroot_transform_at(out, 0, roles, up);
      if (!tr) return tr.error();
      if (auto s = apply_reroot(out, *tr, 0, 1); !s) return s.error();
      c.reference_reroot = *tr;
    }
  }
  return out;
}

std::string clips_index_json(const motion& m, const count_grid& grid, const segmentation& segments,
                             std::span<const clip> clips, const clip_options& options, const clip_source_info& info) {
  const reference_pose ref = detect_reference_pose(m);
  json j;
  j["format"] = "dancecut-clips";
  j["version"] = 1;
  j["generator"] = info.generator;
  j["source"] = {{"path", info.path},
                 {"frames", m.num_frames},
                 {"frame_time_s", m.frame_time_s},
                 {"fps", m.fps()},
                 {"duration_s", m.duration_s()},
                 {"reference_pose", {{"present", ref.present},
                                     {"frame", ref.present ? json(ref.frame) : json(nullptr)},
                                     {"reason", ref.reason}}}};
  j["tempo"] = {{"bpm", grid.bpm()},
                {"source", info.tempo_source.empty() ? std::string("given") : info.tempo_source},
                {"counts", grid.size()},
                {"first_count_s", grid.empty() ? json(nullptr) : json(grid.time_s(0))},
                {"phrase_length", grid.phrase_length()},
                {"phrase_offset", grid.phrase_offset()}};
  j["method"] = std::string(method_name(segments.which));
  j["options"] = {{"pad_frames", options.pad_frames},
                  {"reroot", options.reroot},
                  {"include_reference_pose", options.include_reference_pose}};
  if (!info.parameters_json.empty()) {
    json p = json::parse(info.parameters_json, nullptr, false);
    if (!p.is_discarded()) j["parameters"] = std::move(p);
  }
  json list = json::array();
  for (const clip& c : clips) {
    const std::size_t first_dance = c.has_reference_pose ? 1 : 0;
    list.push_back({
        {"number", c.number},
        {"file", c.file_name},
        {"counts", {{"start", c.start_count},
                    {"end", c.end_count},
                    {"length", c.end_count - c.start_count},
                    {"start_label", c.start_label},
                    {"end_label", c.end_label}}},
        {"frames", {{"segment_first", c.segment_first_frame},
                    {"segment_last", c.segment_last_frame},
                    {"source_begin", c.source_frames.begin},
                    {"source_end", c.source_frames.end},
                    {"pad_before", c.pad_before},
                    {"pad_after", c.pad_after},
                    {"clip_frames", c.num_frames},
                    {"reference_pose_frame", c.has_reference_pose ? json(0) : json(nullptr)},
                    {"segment_first_in_clip", first_dance + c.pad_before}}},
        {"times_s", {{"start", c.start_s},
                     {"end", c.end_s},
                     {"duration", c.end_s - c.start_s},
                     {"clip_start", time_at(static_cast<std::int64_t>(c.source_frames.begin), m.frame_time_s)}}},
        {"cues", cue_list(c.cues)},
        {"score", c.score},
        {"reroot", transform_json(c.reroot)},
        {"reference_reroot", transform_json(c.reference_reroot)},
    });
  }
  j["clips"] = list;
  return j.dump(2) + "\n";
}

namespace {

constexpr const char* k_index_name = "index.json";

error folder_error(error_code code, const std::filesystem::path& path, std::string message) {
  error e = make_error(code, std::move(message));
  e.file = path.string();
  return e;
}

// A name a clips index may list for us to replace or remove: a plain .bvh name in the folder.
bool plain_clip_name(const std::string& name) {
  return !name.empty() && name[0] != '.' && name.find('/') == std::string::npos && name.size() > 4 &&
         name.compare(name.size() - 4, 4, ".bvh") == 0;
}

// The clip files that the index.json in `dir` lists (the files an earlier cut wrote, which this one
// may replace or remove). Empty when there is no index; an error when index.json is not ours.
result<std::set<std::string>> clips_of_earlier_cut(const std::filesystem::path& dir) {
  const auto index = dir / k_index_name;
  std::error_code ec;
  if (!std::filesystem::exists(std::filesystem::symlink_status(index, ec))) return std::set<std::string>{};
  std::ifstream in(index, std::ios::binary);  // read only: not an input of the command
  const json j = json::parse(in, nullptr, false);
  if (j.is_discarded() || !j.is_object() || j.value("format", "") != "dancecut-clips" ||
      !j.contains("clips") || !j["clips"].is_array()) {
    return folder_error(
        error_code::usage, index,
        "is not the index of a dancecut cut; cut replaces only files it wrote. Move it away or cut "
        "into another folder");
  }
  std::set<std::string> names;
  for (const json& c : j["clips"]) {
    if (c.is_object() && c.contains("file") && c["file"].is_string()) {
      const std::string name = c["file"].get<std::string>();
      if (plain_clip_name(name)) names.insert(name);
    }
  }
  return names;
}

// Closes a descriptor when it goes.
struct fd_closer {
  int fd;
  ~fd_closer() {
    if (fd >= 0) ::close(fd);
  }
};

// Refuses a clip name that is taken by a file the earlier cut (its index.json) did not write, or
// by anything but a regular file.
status check_names_are_ours(const std::filesystem::path& dir, const std::vector<clip>& planned,
                            const std::set<std::string>& earlier) {
  std::set<std::string> wanted{k_index_name};
  for (const clip& c : planned) wanted.insert(c.file_name);
  for (const std::string& name : wanted) {
    const auto p = dir / name;
    struct stat st {};
    if (::lstat(p.c_str(), &st) != 0) continue;
    if (name != k_index_name && earlier.count(name) == 0) {
      return folder_error(
          error_code::usage, p,
          "exists and is not listed in the folder's index.json; cut replaces only files it wrote. "
          "Move it away or cut into another folder");
    }
    if (!S_ISREG(st.st_mode))
      return folder_error(error_code::usage, p, "is not a regular file; cut replaces only files it wrote");
  }
  return ok_status();
}

// The earlier cut's files still there (and its index), to be moved aside on commit; an input of
// this run among them is refused.
result<std::vector<std::string>> files_to_replace(const std::filesystem::path& dir,
                                                  const std::set<std::string>& earlier) {
  std::error_code ec;
  std::vector<std::string> replaced;
  for (const std::string& name : earlier) {
    const auto p = dir / name;
    if (!std::filesystem::exists(std::filesystem::symlink_status(p, ec))) continue;
    if (const auto input = input_file_at(p)) {
      return folder_error(
          error_code::usage, p,
          "is the input " + *input + "; the cut would replace or remove it. Cut into another folder");
    }
    replaced.push_back(name);
  }
  if (std::filesystem::exists(std::filesystem::symlink_status(dir / k_index_name, ec)))
    replaced.push_back(k_index_name);
  return replaced;
}

// Every clip (extract_clip completes its record) and the index written into the staging folder;
// errors name the final path in `dir`.
status stage_clips(const std::filesystem::path& dir, const std::filesystem::path& staging, const motion& m,
                   const count_grid& grid, const segmentation& segments, std::vector<clip>& planned,
                   const clip_options& options, const clip_source_info& info) {
  for (clip& c : planned) {
    auto cm = extract_clip(m, c, options);
    if (!cm) return cm.error();
    const auto staged = staging / c.file_name;
    const frame_range all{0, cm->num_frames};
    const status s =
        options.format == motion_format::gltf  ? write_motion_assimp(staged, *cm, all, motion_format::gltf)
        : options.format == motion_format::vmd ? write_vmd_clip(staged, *cm, all, options.vmd_model_name)
                                               : write_bvh_file(staged, *cm, all);
    if (!s) return with_file(s.error(), (dir / c.file_name).string());
  }
  if (auto s = write_file_atomically(staging / k_index_name,
                                     clips_index_json(m, grid, segments, planned, options, info));
      !s)
    return with_file(s.error(), (dir / k_index_name).string());
  return ok_status();
}

// The swap: the earlier cut's files aside into the staging folder, the new ones in, the index
// last; with SIGINT/SIGTERM held until done, so an interrupt leaves the old set or the new one,
// never a mix. A failed rename undoes the ones before it.
status swap_into_place(const std::filesystem::path& dir, const std::filesystem::path& staging,
                       const std::vector<std::string>& replaced, const std::vector<clip>& planned) {
  const detail::signals_blocked hold;
  std::vector<std::pair<std::filesystem::path, std::filesystem::path>> done;  // (from, to), for undoing
  const auto move = [&](const std::filesystem::path& from, const std::filesystem::path& to) {
    if (::rename(from.c_str(), to.c_str()) != 0) return false;
    done.emplace_back(from, to);
    return true;
  };
  bool moved = true;
  for (const std::string& name : replaced) {
    if (!(moved = move(dir / name, staging / (".old-" + name)))) break;
  }
  for (const clip& c : planned) {
    if (!moved) break;
    moved = move(staging / c.file_name, dir / c.file_name);
  }
  if (moved) moved = move(staging / k_index_name, dir / k_index_name);
  if (moved) return ok_status();
  const int err = errno;
  for (auto it = done.rbegin(); it != done.rend(); ++it) ::rename(it->second.c_str(), it->first.c_str());
  return detail::errno_error(dir, "cannot move the finished clips into place", err);
}

}  // namespace

result<std::vector<clip>> write_clips(const std::filesystem::path& dir, const motion& m, const count_grid& grid,
                                      const segmentation& segments, const clip_options& options,
                                      const clip_source_info& info) {
  auto planned = plan_clips(m, grid, segments, options);
  if (!planned) return planned.error();
  std::error_code ec;
  const bool existed = std::filesystem::exists(dir, ec);
  if (existed && !std::filesystem::is_directory(dir, ec)) {
    return folder_error(error_code::io, dir,
                        "is a file; expected a folder for the clips (created if missing)");
  }
  // The folder as it was is restored on any failure: a folder this run created goes again (watched
  // before it exists, so a signal cannot come between its creation and the watch).
  detail::remove_on_signal created(dir, detail::remove_on_signal::kind::empty_folder);
  if (existed) created.release();
  if (!existed) {
    std::filesystem::create_directories(dir, ec);
    if (ec || !std::filesystem::is_directory(dir)) {
      return folder_error(error_code::io, dir,
                          "cannot create the output folder" + (ec ? ": " + ec.message() : std::string()));
    }
  }
  const auto fail = [&](error e) -> result<std::vector<clip>> {
    if (!existed) ::rmdir(dir.c_str());
    return e;
  };
  // One cut at a time in a folder: a second one waits here.
  const fd_closer lock{::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC)};
  if (lock.fd < 0) return fail(detail::errno_error(dir, "cannot open the output folder", errno));
  ::flock(lock.fd, LOCK_EX);
  detail::remove_stale_temps(dir);

  // What is ours to replace or remove: the files the earlier cut's index lists, and the index.
  auto earlier = clips_of_earlier_cut(dir);
  if (!earlier) return fail(std::move(earlier).take_error());
  if (status s = check_names_are_ours(dir, *planned, *earlier); !s) return fail(s.error());
  auto replaced = files_to_replace(dir, *earlier);
  if (!replaced) return fail(std::move(replaced).take_error());

  // Build the whole set in a temporary folder inside `dir` (same file system: renames only).
  const auto staging = detail::temp_path_in(dir, "cut");
  detail::remove_on_signal guard(staging, detail::remove_on_signal::kind::folder_of_files);
  if (::mkdir(staging.c_str(), 0700) != 0)
    return fail(detail::errno_error(dir, "cannot write in the output folder", errno));
  const fd_closer staging_lock{::open(staging.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC)};
  if (staging_lock.fd >= 0) ::flock(staging_lock.fd, LOCK_EX);  // tells a later run its writer is alive
  const auto discard = [&](error e) {
    detail::remove_folder_of_files(staging.c_str());
    guard.release();
    return fail(std::move(e));
  };
  if (status s = stage_clips(dir, staging, m, grid, segments, *planned, options, info); !s)
    return discard(s.error());
  if (status s = swap_into_place(dir, staging, *replaced, *planned); !s) return discard(s.error());
  detail::remove_folder_of_files(staging.c_str());  // the earlier cut's files
  guard.release();
  created.release();
  return planned;
}

}  // namespace dancecut
