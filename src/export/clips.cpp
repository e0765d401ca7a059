#include "dancecut/export/clips.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <system_error>

#include "dancecut/core/atomic_file.h"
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
    const body_roles roles = find_body_roles(m.skeleton, options.joints);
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

result<std::vector<clip>> write_clips(const std::filesystem::path& dir, const motion& m, const count_grid& grid,
                                      const segmentation& segments, const clip_options& options,
                                      const clip_source_info& info) {
  auto planned = plan_clips(m, grid, segments, options);
  if (!planned) return planned.error();
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec || !std::filesystem::is_directory(dir)) {
    return error{error_code::io, dir.string(), 0, 0,
                 "cannot create the output folder" + (ec ? ": " + ec.message() : std::string(" (a file is in the way)"))};
  }
  for (clip& c : *planned) {
    auto cm = extract_clip(m, c, options);
    if (!cm) return cm.error();
    const frame_range all{0, cm->num_frames};
    const status s = options.format == motion_format::gltf
                         ? write_motion_assimp(dir / c.file_name, *cm, all, motion_format::gltf)
                     : options.format == motion_format::vmd
                         ? write_vmd_clip(dir / c.file_name, *cm, all, info.model_name)
                         : write_bvh_file(dir / c.file_name, *cm, all);
    if (!s) return s.error();
  }
  if (auto s = write_file_atomically(dir / "index.json", clips_index_json(m, grid, segments, *planned, options, info)); !s) {
    return s.error();
  }
  return planned;
}

}  // namespace dancecut
