// The browser viewer: one self-contained HTML page (docs/viewer.md) showing one or more dancers
// in 3D with their count grid and segments on a shared timeline, and optionally the song.
//
// The page is the template bundled at build time from viewer/ (three.js included, nothing loaded
// from the network) with a JSON data block (format "dancecut-view", docs/viewer.md): per dancer,
// the world positions of every point for every frame from forward kinematics, in metres, Y up,
// floor at 0, as little-endian float32 in base64; the count grid; the segments.
#pragma once

#include <array>
#include <cstddef>
#include <filesystem>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "dancecut/core/error.h"
#include "dancecut/segment/count_grid.h"
#include "dancecut/segment/segmentation.h"
#include "dancecut/skeleton/body.h"
#include "dancecut/skeleton/motion.h"

namespace dancecut {

// The world positions the page draws, derived from forward kinematics.
struct view_positions {
  std::size_t num_frames = 0;
  std::size_t num_points = 0;
  std::vector<float> xyz_m;            // num_frames * num_points * 3, frame-major, metres, Y up
  double to_m = 0.0;                   // metres per file unit used (body_measures, or from the height)
  std::string unit;                    // body_measures::unit_guess, or "scaled" when guessed from height
  double floor_file_units = 0.0;       // the floor height subtracted, file units along the up axis
  double height_m = 0.0;               // rest-pose height in metres
  std::array<double, 2> forward_xz{0.0, 1.0};  // mean facing direction on the floor (unit, X and Z)
  int root_point = 0;                  // hips (or point 0): what the page follows and lays out
  int head_point = -1;                 // head joint, -1 if none
  int head_end_point = -1;             // the head's End Site, -1 if none
};

// Runs forward kinematics over every frame and converts to the page's frame: metres (from the
// unit guess of measure_body, or scaled so the rest pose is 1.7 m tall when the unit is unknown),
// Y up (a Z-up file is turned -90 degrees about X), the floor (median over frames of the lowest
// point) at height 0. The facing direction is (left hip - right hip) x up, averaged over the frames
// after any reference pose (shoulders if hips are missing; +Z if neither). Fails (error_code::missing)
// for a motion with no frames, and with forward_kinematics' errors.
result<view_positions> compute_view_positions(const motion& m, const body_roles& roles);

// One dancer of the page.
struct view_dancer {
  std::string name;                                  // shown on the page (e.g. the file's stem)
  const dancecut::motion* source_motion = nullptr;   // required
  const count_grid* grid = nullptr;                  // optional: no count grid when null
  const segmentation* segments = nullptr;            // optional: no segments when null
  std::vector<std::string> segment_labels;           // optional: a name per segment (compose: its unit)
  std::string tempo_source;                          // how the tempo was obtained, shown in the header
  const joint_mapping* joints = nullptr;             // optional --joints mapping for the body roles
  std::string content_hash;                          // the take's content hash (core/content_hash.h), optional
  // Optional: the dancecut-segments document of `segments` (docs/formats/segments-json.md), JSON
  // text. The edit mode saves a copy of it with the edited boundaries, so the download has the
  // same format, version, input, tempo and parameters as `dancecut segment --format json`.
  std::string segments_document;
};

// A song embedded in the page.
struct view_audio {
  std::string name;       // file name shown in the page
  std::string mime;       // "audio/wav", "audio/flac", "audio/ogg" or "audio/mpeg"
  std::string bytes;      // the file's bytes
  double offset_s = 0.0;  // song time at motion time 0 (song time = motion time + offset_s)
};

// Reads a song for embedding. The type is recognised from the file's first bytes (RIFF/WAVE,
// fLaC, OggS, ID3 or an MPEG frame sync), not its extension. Fails with error_code::io when the
// file cannot be read and error_code::value when it is empty or none of these formats (the
// message says what the first bytes were and what was expected).
result<view_audio> read_view_audio(const std::filesystem::path& path, double offset_s = 0.0);

// What the page is for: watching, fixing the cuts, or an annotator's own marks (docs/viewer.md).
enum class view_mode { view, edit, annotate };
// "view", "edit", "annotate".
std::string_view view_mode_name(view_mode mode);

struct view_page_options {
  std::string title;      // the page title; the dancers' names when empty
  std::string generator;  // e.g. "dancecut 0.1.0 view", shown in the header
  view_mode mode = view_mode::view;
  std::string annotator;         // annotate: the annotator's name, written into the truth file
  bool show_automatic = true;    // annotate: show the automatic segments (off unless asked)
};

// True when this build embeds the bundled page (see cmake/viewer.cmake).
bool view_page_available();

// The page's JSON data block (format "dancecut-view", version 1), for tests and tools. Fails with
// error_code::usage when there is no dancer or a dancer has no motion, error_code::value when a
// grid or segmentation does not match its motion's frame time or frame count, and with
// compute_view_positions' errors.
result<std::string> view_data_json(std::span<const view_dancer> dancers, const view_audio* audio,
                                   const view_page_options& options);

// The complete HTML page: the bundled template with the title and the data filled in. Fails as
// view_data_json, and with error_code::missing when the build has no bundled page (the message
// says to run `npm ci` in viewer/ and re-run cmake).
result<std::string> render_view_page(std::span<const view_dancer> dancers, const view_audio* audio,
                                     const view_page_options& options);

}  // namespace dancecut
