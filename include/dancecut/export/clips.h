// Exporting segments as clips: each segment of a segmentation written as its own BVH file (the same
// skeleton, its frame range), plus index.json describing every clip (docs/clips.md,
// docs/formats/clips-index-json.md).
//
// A segment from count a to count b covers frames [frame(a), frame(b)] INCLUSIVE, so a clip lasts
// exactly the segment's duration and the last frame of one clip is the first of the next. Files are
// named by position (1-based) and counts: seg03_c016-c024.bvh.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "dancecut/bvh/writer.h"
#include "dancecut/core/error.h"
#include "dancecut/export/reroot.h"
#include "dancecut/io/motion_file.h"
#include "dancecut/segment/count_grid.h"
#include "dancecut/segment/segmentation.h"
#include "dancecut/skeleton/body.h"
#include "dancecut/skeleton/motion.h"

namespace dancecut {

struct clip_options {
  // Frames added on each side for blending, clamped to the motion (and never into the reference
  // pose frame). 0 by default: clips are exactly their segments.
  std::size_t pad_frames = 0;
  // Move each clip to the origin facing forward at its first frame (reroot.h).
  bool reroot = false;
  // Put the leading reference pose (T-pose) frame first in each clip, for tools that need a bind
  // pose. When rerooting, that frame is rerooted on its own (to the origin, facing forward).
  bool include_reference_pose = false;
  // Optional --joints mapping for the body roles (used by reroot to find the hips).
  const joint_mapping* joints = nullptr;
  // File format of the clips: motion_format::bvh (".bvh"), motion_format::gltf (glTF 2.0 binary,
  // ".glb", io/motion_export.h) or motion_format::vmd (".vmd", a motion on an MMD skeleton,
  // io/mmd.h). FBX and Collada are refused (error_code::usage).
  motion_format format = motion_format::bvh;
  // VMD clips: the model name they record (at most 20 Shift-JIS bytes).
  std::string vmd_model_name = "dancecut";
};

// One clip: where it comes from and what it holds.
struct clip {
  std::size_t number = 0;          // 1-based position
  std::string file_name;           // "seg03_c016-c024.bvh"
  std::size_t start_count = 0, end_count = 0;
  std::string start_label, end_label;        // "3.1", "4.1"
  std::int64_t segment_first_frame = 0;      // frame of start_count
  std::int64_t segment_last_frame = 0;       // frame of end_count (inclusive)
  frame_range source_frames;                 // padded source frames [begin, end)
  std::size_t pad_before = 0, pad_after = 0; // frames actually added
  double start_s = 0.0, end_s = 0.0;         // segment times in the source
  std::uint32_t cues = 0;                    // cues of the boundary that starts the segment
  double score = 0.0;                        // that boundary's score (0 when none)
  bool has_reference_pose = false;           // frame 0 of the clip is the reference pose
  std::size_t num_frames = 0;                // frames in the written clip
  std::optional<reroot_transform> reroot;    // set when rerooted
  std::optional<reroot_transform> reference_reroot;  // the reference frame's own transform
};

// "seg03_c016-c024.bvh": the number with at least 2 digits (more when num_clips > 99), the counts
// with at least 3.
std::string clip_file_name(std::size_t number, std::size_t num_clips, std::size_t start_count, std::size_t end_count);

// The clips of `segments` on `grid` with `options` (no file written). Fails with error_code::usage
// when options.include_reference_pose is set but the motion has no reference pose (the message
// says why none was detected), error_code::value when the grid does not match the motion or a
// segment is outside it or empty.
result<std::vector<clip>> plan_clips(const motion& m, const count_grid& grid, const segmentation& segments,
                                     const clip_options& options);

// The motion of one planned clip (reference frame first when c.has_reference_pose), rerooted when
// options.reroot (filling c.reroot and c.reference_reroot). Fails as apply_reroot.
result<motion> extract_clip(const motion& m, clip& c, const clip_options& options);

// What index.json records about the input and the tempo.
struct clip_source_info {
  std::string path;            // the BVH file, as given
  std::string tempo_source;    // "given", "estimated from motion", ...
  std::string generator;       // "dancecut 0.1.0 cut"
  // The analysis parameters (feature thresholds and segmentation options, as the "parameters"
  // object of docs/formats/segments-json.md), JSON text written as index.json's "parameters";
  // omitted when empty. Not valid JSON: omitted too.
  std::string parameters_json;
};

// index.json's text (format "dancecut-clips", version 1).
std::string clips_index_json(const motion& m, const count_grid& grid, const segmentation& segments,
                             std::span<const clip> clips, const clip_options& options, const clip_source_info& info);

// Plans, extracts and writes every clip into `dir` (created when missing), with index.json, as one
// set: the clips are built in a temporary folder inside `dir`, then swapped in by renames (the
// earlier cut's files aside, the new ones in, index.json last) with SIGINT/SIGTERM/SIGHUP held
// until the swap is done. A failed or interrupted cut leaves `dir` as it was (a folder it created
// is removed); a successful one leaves exactly the clips index.json lists: the files an earlier
// index.json listed and this cut does not write are removed. Files that no index lists are never
// replaced or removed: a clip name taken by one, or an index.json that is not a clips index, is
// refused before anything is written. Returns the clips written. Fails with plan_clips' and
// extract_clip's errors, error_code::usage for such a refusal (or an input in the way),
// error_code::io when `dir` is a file or cannot be created, error_code::io / error_code::runtime as
// write_file_atomically.
result<std::vector<clip>> write_clips(const std::filesystem::path& dir, const motion& m, const count_grid& grid,
                                      const segmentation& segments, const clip_options& options,
                                      const clip_source_info& info);

}  // namespace dancecut
