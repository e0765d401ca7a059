#include "dancecut/view/report.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <iterator>
#include <sstream>
#include <string_view>

#include <nlohmann/json.hpp>

#include "dancecut/core/input_file.h"
#include "dancecut/skeleton/forward_kinematics.h"
#include "dancecut/core/format.h"
#include "view/detail/base64.h"
#include "view/detail/page_template.h"

namespace dancecut {
namespace {

using json = nlohmann::json;

constexpr double k_default_height_m = 1.7;  // assumed dancer height when the file's unit is unknown

int axis_index(axis a) { return a == axis::x ? 0 : (a == axis::y ? 1 : 2); }

// The file's position in the page's frame (Y up), before scaling and the floor shift.
Eigen::Vector3d to_y_up(const Eigen::Vector3d& p, axis up) {
  if (up == axis::z) return {p.x(), p.z(), -p.y()};
  if (up == axis::x) return {p.y(), p.x(), -p.z()};
  return p;
}

std::string float32_base64(const std::vector<float>& values) {
  std::string bytes(values.size() * sizeof(float), '\0');
  for (std::size_t i = 0; i < values.size(); ++i) {
    std::uint32_t u = 0;
    std::memcpy(&u, &values[i], sizeof u);
    // Shifts take the value's bytes, so the output is little-endian on any host.
    for (int b = 0; b < 4; ++b) bytes[i * 4 + static_cast<std::size_t>(b)] = static_cast<char>((u >> (8 * b)) & 0xffu);
  }
  return detail::base64_encode(bytes);
}

// HTML-escapes text for the <title> element.
std::string html_escape(std::string_view s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

// JSON that is safe inside <script type="application/json">: every '<', '>' and '&' (they only
// occur inside strings) written as \u escapes, so no "</script" or "<!--" can appear.
std::string script_safe_json(const json& j) {
  const std::string text = j.dump(-1, ' ', false, json::error_handler_t::replace);
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    if (c == '<') out += "\\u003c";
    else if (c == '>') out += "\\u003e";
    else if (c == '&') out += "\\u0026";
    else out += c;
  }
  return out;
}

json cue_list(std::uint32_t cues) {
  json a = json::array();
  for (std::string_view n : cue_names(cues)) a.push_back(std::string(n));
  return a;
}

result<json> dancer_json(const view_dancer& d) {
  const motion& m = *d.source_motion;
  const body_roles roles = find_body_roles(m, d.joints);
  auto pos = compute_view_positions(m, roles);
  if (!pos) return pos.error();
  const reference_pose ref = detect_reference_pose(m);

  json j;
  j["name"] = d.name;
  j["source"] = m.source;
  j["frame_time_s"] = m.frame_time_s;
  j["num_frames"] = m.num_frames;
  j["num_points"] = m.skeleton.num_points();
  j["names"] = m.skeleton.names;
  j["parents"] = m.skeleton.parents;
  json ends = json::array();
  for (std::uint8_t e : m.skeleton.end_site) ends.push_back(e != 0 ? 1 : 0);
  j["end_site"] = ends;
  j["root_point"] = pos->root_point;
  j["head_point"] = pos->head_point;
  j["head_end_point"] = pos->head_end_point;
  j["height_m"] = pos->height_m;
  j["forward"] = {pos->forward_xz[0], pos->forward_xz[1]};
  j["unit"] = pos->unit;
  j["to_m"] = pos->to_m;
  j["reference_pose_frame"] = ref.present ? json(ref.frame) : json(nullptr);
  j["positions_f32_b64"] = float32_base64(pos->xyz_m);

  json counts;
  counts["times_s"] = json::array();
  counts["labels"] = json::array();
  counts["phrase_start"] = json::array();
  counts["frames"] = json::array();
  if (d.grid != nullptr) {
    const count_grid& g = *d.grid;
    if (std::abs(g.frame_time_s() - m.frame_time_s) > 1e-12 || g.num_frames() != m.num_frames) {
      return make_error(error_code::value, "view: the count grid of " + d.name + " is for " +
                                               std::to_string(g.num_frames()) + " frames of " +
                                               format_number(g.frame_time_s()) + " s, but the motion has " +
                                               std::to_string(m.num_frames) + " frames of " +
                                               format_number(m.frame_time_s) + " s");
    }
    for (std::size_t k = 0; k < g.size(); ++k) {
      counts["times_s"].push_back(g.time_s(k));
      counts["labels"].push_back(g.label(k));
      counts["phrase_start"].push_back(g.is_phrase_start(k) ? 1 : 0);
      counts["frames"].push_back(g.frame(k));
    }
    counts["phrase_length"] = g.phrase_length();
    counts["phrase_offset"] = g.phrase_offset();
    j["tempo"] = {{"bpm", g.bpm()}, {"source", d.tempo_source.empty() ? std::string("given") : d.tempo_source}};
  }
  j["counts"] = counts;

  json segs = json::array();
  if (d.segments != nullptr) {
    const segmentation& s = *d.segments;
    j["method"] = std::string(method_name(s.which));
    for (const segment_span& sp : s.segments) {
      if (d.grid == nullptr || sp.end_count >= d.grid->size() || sp.start_count > sp.end_count) {
        return make_error(error_code::value, "view: segment c" + std::to_string(sp.start_count) + "-c" +
                                                 std::to_string(sp.end_count) + " of " + d.name +
                                                 " lies outside its count grid of " +
                                                 std::to_string(d.grid ? d.grid->size() : 0) + " counts");
      }
      double score = 0.0;
      for (const boundary& b : s.boundaries) {
        if (b.count == sp.start_count) score = b.score;
      }
      segs.push_back({{"start_count", sp.start_count},
                      {"end_count", sp.end_count},
                      {"start_label", d.grid->label(sp.start_count)},
                      {"end_label", d.grid->label(sp.end_count)},
                      {"start_frame", sp.start_frame},
                      {"end_frame", sp.end_frame},
                      {"start_s", sp.start_s},
                      {"end_s", sp.end_s},
                      {"cues", cue_list(sp.cues)},
                      {"score", score}});
      const std::size_t si = segs.size() - 1;
      if (si < d.segment_labels.size()) segs.back()["label"] = d.segment_labels[si];
    }
  }
  j["segments"] = segs;
  j["content_hash"] = d.content_hash;
  if (!d.segments_document.empty()) {
    json doc = json::parse(d.segments_document, nullptr, false);
    if (doc.is_discarded() || !doc.is_object()) {
      return make_error(error_code::value, "view: the segments document of " + d.name + " is not a JSON object");
    }
    j["segments_document"] = std::move(doc);
  }
  return j;
}

}  // namespace

std::string_view view_mode_name(view_mode mode) {
  switch (mode) {
    case view_mode::view: return "view";
    case view_mode::edit: return "edit";
    case view_mode::annotate: return "annotate";
  }
  return "view";
}

result<view_positions> compute_view_positions(const motion& m, const body_roles& roles) {
  if (m.num_frames == 0) {
    return make_error(error_code::missing, m.source + ": the motion has no frames; the viewer needs at least one");
  }
  auto fk = forward_kinematics(m, fk_options{0, m.num_frames, false});
  if (!fk) return fk.error();
  const body_measures body = measure_body(m, roles);
  const reference_pose ref = detect_reference_pose(m);
  const std::size_t np = m.skeleton.num_points();
  const std::size_t nf = m.num_frames;
  const int up = axis_index(body.up);

  view_positions out;
  out.num_frames = nf;
  out.num_points = np;
  if (body.unit_to_m > 0.0) {
    out.to_m = body.unit_to_m;
    out.unit = body.unit_guess;
  } else {
    out.to_m = body.height > 0.0 ? k_default_height_m / body.height : 0.01;
    out.unit = "scaled";
  }
  out.height_m = body.height * out.to_m;

  // Floor: the median over frames of each frame's lowest point (robust to jumps).
  const std::size_t first = (ref.present && nf > 1) ? ref.frame + 1 : 0;
  std::vector<double> lowest;
  lowest.reserve(nf - first);
  for (std::size_t f = first; f < nf; ++f) {
    double lo = INFINITY;
    for (std::size_t p = 0; p < np; ++p) lo = std::min(lo, fk->position(f, p)[up]);
    lowest.push_back(lo);
  }
  std::nth_element(lowest.begin(), lowest.begin() + static_cast<std::ptrdiff_t>(lowest.size() / 2), lowest.end());
  out.floor_file_units = lowest.empty() ? 0.0 : lowest[lowest.size() / 2];

  Eigen::Vector3d shift = Eigen::Vector3d::Zero();
  shift[up] = -out.floor_file_units;
  out.xyz_m.resize(nf * np * 3);
  for (std::size_t f = 0; f < nf; ++f) {
    for (std::size_t p = 0; p < np; ++p) {
      const Eigen::Vector3d q = to_y_up(fk->position(f, p) + shift, body.up) * out.to_m;
      float* o = &out.xyz_m[(f * np + p) * 3];
      o[0] = static_cast<float>(q.x());
      o[1] = static_cast<float>(q.y());
      o[2] = static_cast<float>(q.z());
    }
  }

  // Facing: (left - right) x up, averaged (as unit vectors on the floor) over the dance.
  int left = roles[role::left_hip], right = roles[role::right_hip];
  if (left < 0 || right < 0) {
    left = roles[role::left_shoulder];
    right = roles[role::right_shoulder];
  }
  if (left >= 0 && right >= 0) {
    double sx = 0.0, sz = 0.0;
    for (std::size_t f = first; f < nf; ++f) {
      const float* l = &out.xyz_m[(f * np + static_cast<std::size_t>(left)) * 3];
      const float* r = &out.xyz_m[(f * np + static_cast<std::size_t>(right)) * 3];
      // lateral x (0, 1, 0) = (-lateral.z, 0, lateral.x)
      const double fx = -static_cast<double>(l[2] - r[2]);
      const double fz = static_cast<double>(l[0] - r[0]);
      const double len = std::hypot(fx, fz);
      if (len > 1e-9) {
        sx += fx / len;
        sz += fz / len;
      }
    }
    const double len = std::hypot(sx, sz);
    if (len > 1e-9) out.forward_xz = {sx / len, sz / len};
  }

  out.root_point = roles.has(role::hips) ? roles[role::hips] : 0;
  out.head_point = roles[role::head];
  if (out.head_point >= 0) {
    for (std::size_t p = 0; p < np; ++p) {
      if (m.skeleton.parents[p] == out.head_point && m.skeleton.end_site[p] != 0) {
        out.head_end_point = static_cast<int>(p);
        break;
      }
    }
  }
  return out;
}

result<view_audio> read_view_audio(const std::filesystem::path& path, double offset_s) {
  auto read = read_input_file(path, "a song (WAV, FLAC, OGG or MP3)");
  if (!read) return std::move(read).take_error();
  const std::string bytes = std::move(*read);
  if (!std::isfinite(offset_s)) {
    return error{error_code::value, path.string(), 0, 0, "the audio offset is not a finite number of seconds"};
  }
  const auto starts = [&](std::size_t at, std::string_view magic) {
    return bytes.size() >= at + magic.size() && std::string_view(bytes).substr(at, magic.size()) == magic;
  };
  std::string mime;
  if (starts(0, "RIFF") && starts(8, "WAVE")) mime = "audio/wav";
  else if (starts(0, "fLaC")) mime = "audio/flac";
  else if (starts(0, "OggS")) mime = "audio/ogg";
  else if (starts(0, "ID3") || (bytes.size() >= 2 && static_cast<unsigned char>(bytes[0]) == 0xff &&
                                 (static_cast<unsigned char>(bytes[1]) & 0xe0) == 0xe0)) mime = "audio/mpeg";
  if (mime.empty()) {
    std::ostringstream first;
    for (std::size_t i = 0; i < std::min<std::size_t>(bytes.size(), 4); ++i) {
      const unsigned char c = static_cast<unsigned char>(bytes[i]);
      first << (c >= 32 && c < 127 ? static_cast<char>(c) : '.');
    }
    return error{error_code::value, path.string(), 0, 0,
                 bytes.empty() ? std::string("the song file is empty")
                               : "the song starts with \"" + first.str() +
                                     "\", expected a WAV (RIFF/WAVE), FLAC (fLaC), OGG (OggS) or MP3 (ID3 or an MPEG frame) file"};
  }
  view_audio a;
  a.name = path.filename().string();
  a.mime = mime;
  a.bytes = std::move(bytes);
  a.offset_s = offset_s;
  return a;
}

bool view_page_available() { return !detail::viewer_page_template().empty(); }

result<std::string> view_data_json(std::span<const view_dancer> dancers, const view_audio* audio,
                                   const view_page_options& options) {
  if (dancers.empty()) return make_error(error_code::usage, "view: no dancer given; expected at least one BVH file");
  json j;
  j["format"] = "dancecut-view";
  j["version"] = 1;
  j["title"] = options.title;
  j["generator"] = options.generator;
  j["mode"] = std::string(view_mode_name(options.mode));
  j["annotator"] = options.annotator;
  j["show_automatic"] = options.mode != view_mode::annotate || options.show_automatic;
  j["dancers"] = json::array();
  for (const view_dancer& d : dancers) {
    if (d.source_motion == nullptr) return make_error(error_code::usage, "view: dancer " + d.name + " has no motion");
    auto dj = dancer_json(d);
    if (!dj) return dj.error();
    j["dancers"].push_back(std::move(*dj));
  }
  if (audio != nullptr) {
    j["audio"] = {{"name", audio->name},
                  {"mime", audio->mime},
                  {"offset_s", audio->offset_s},
                  {"bytes", audio->bytes.size()},
                  {"data_b64", detail::base64_encode(audio->bytes)}};
  } else {
    j["audio"] = nullptr;
  }
  return script_safe_json(j);
}

result<std::string> render_view_page(std::span<const view_dancer> dancers, const view_audio* audio,
                                     const view_page_options& options) {
  const std::string_view page = detail::viewer_page_template();
  if (page.empty()) {
    return make_error(error_code::missing,
                      "this dancecut was built without the viewer page (viewer/node_modules was missing when "
                      "cmake ran): run `npm ci` in the source tree's viewer/ folder, re-run cmake and rebuild");
  }
  auto data = view_data_json(dancers, audio, options);
  if (!data) return data.error();
  std::string title = options.title;
  if (title.empty()) {
    for (const view_dancer& d : dancers) title += (title.empty() ? "" : ", ") + d.name;
    title = "dancecut view: " + title;
  }
  constexpr std::string_view k_title = "__DANCECUT_TITLE__";
  constexpr std::string_view k_data = "__DANCECUT_DATA__";
  const std::size_t at_title = page.find(k_title);
  const std::size_t at_data = page.find(k_data);
  if (at_title == std::string_view::npos || at_data == std::string_view::npos || at_title > at_data) {
    return make_error(error_code::internal, "the bundled viewer page lacks its __DANCECUT_TITLE__/__DANCECUT_DATA__ markers");
  }
  std::string out;
  out.reserve(page.size() + data->size() + title.size());
  out.append(page.substr(0, at_title));
  out.append(html_escape(title));
  out.append(page.substr(at_title + k_title.size(), at_data - at_title - k_title.size()));
  out.append(*data);
  out.append(page.substr(at_data + k_data.size()));
  return out;
}

}  // namespace dancecut
