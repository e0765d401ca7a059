#include "dancecut/segment/segments_json.h"

#include "dancecut/core/input_file.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

namespace dancecut {

namespace {

using json = nlohmann::json;

constexpr const char* k_expected =
    "expected the output of dancecut segment --format json or a page's saved segments";

error at(std::string_view source, std::string message) {
  return with_file(make_error(error_code::syntax, std::move(message)), std::string(source));
}

std::uint32_t cues_from_names(const json& names) {
  std::uint32_t bits = 0;
  if (!names.is_array()) return bits;
  for (const json& n : names) {
    if (!n.is_string()) continue;
    for (std::uint32_t b = 0; b < 32; ++b) {
      const std::vector<std::string_view> one = cue_names(1u << b);
      if (!one.empty() && one.front() == n.get<std::string>()) bits |= 1u << b;
    }
  }
  return bits;
}

result<std::vector<segments_boundary>> read_boundaries(const json& a, std::string_view field,
                                                       std::string_view source) {
  if (!a.is_array()) return at(source, "\"" + std::string(field) + "\" is not an array; " + k_expected);
  std::vector<segments_boundary> out;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const json& b = a[i];
    const std::string where = std::string(field) + "[" + std::to_string(i) + "]";
    if (!b.is_object() || !b.contains("count") || !b["count"].is_number_integer() ||
        b["count"].get<std::int64_t>() < 0) {
      return at(source,
                where + " has no integer \"count\" >= 0; expected {\"count\": K, \"time_s\": T, ...}");
    }
    segments_boundary sb;
    sb.count = b["count"].get<std::size_t>();
    if (b.contains("time_s") && b["time_s"].is_number()) sb.time_s = b["time_s"].get<double>();
    if (b.contains("cues")) sb.cues = cues_from_names(b["cues"]);
    if (b.contains("score") && b["score"].is_number()) sb.score = b["score"].get<double>();
    out.push_back(sb);
  }
  return out;
}

}  // namespace

result<segments_document> parse_segments_json(std::string_view text, std::string_view source) {
  json j;
  try {
    j = json::parse(text);
  } catch (const json::exception& ex) {
    return at(source, std::string("not valid JSON (") + ex.what() + "); " + k_expected);
  }
  if (!j.is_object()) return at(source, std::string("not a JSON object; ") + k_expected);
  const std::string format = j.value("format", std::string());
  if (format != k_segments_format) {
    return at(source, "format is \"" + format + "\", not \"" + k_segments_format + "\"; " + k_expected);
  }
  segments_document d;
  d.path = std::string(source);
  d.version = j.contains("version") && j["version"].is_number_integer() ? j["version"].get<int>() : 0;
  if (d.version < 1) return at(source, "no integer \"version\"; expected 1");
  if (d.version > k_segments_format_version) {
    return with_file(
        make_error(error_code::value, "version " + std::to_string(d.version) +
                                          " is newer than this dancecut reads (" +
                                          std::to_string(k_segments_format_version) + "); update dancecut"),
        std::string(source));
  }
  try {
    d.origin = j.value("source", std::string(k_segments_source_automatic));
    if (d.origin != k_segments_source_automatic && d.origin != k_segments_source_edited) {
      return at(source, "\"source\" is \"" + d.origin + "\"; expected \"automatic\" or \"edited\"");
    }
    d.method = j.value("method", std::string());
    const json input = j.contains("input") && j["input"].is_object() ? j["input"] : json::object();
    d.input_path = input.value("path", std::string());
    d.frames = input.value("frames", std::size_t{0});
    d.frame_time_s = input.value("frame_time_s", 0.0);
    d.content_hash = input.value("content_hash", std::string());
    const json t = j.contains("tempo") && j["tempo"].is_object() ? j["tempo"] : json::object();
    const std::string kind = t.value("source", std::string("manual"));
    d.tempo.kind = kind == "beats" ? tempo_kind::beats
                   : kind == "estimated" ? tempo_kind::estimated
                   : kind == "estimated_audio" ? tempo_kind::estimated_audio
                                               : tempo_kind::manual;
    d.tempo.description = t.value("description", std::string());
    d.tempo.bpm = t.value("bpm", 0.0);
    d.tempo.start_s = t.value("start_s", -1.0);
    d.tempo.beats_file = t.value("beats_file", std::string());
    if (t.contains("tempo_confidence") && t["tempo_confidence"].is_number())
      d.tempo.tempo_confidence = t["tempo_confidence"].get<double>();
    if (t.contains("phase_confidence") && t["phase_confidence"].is_number())
      d.tempo.phase_confidence = t["phase_confidence"].get<double>();
    d.mean_bpm = t.value("mean_bpm", d.tempo.bpm);
    d.counts = t.value("counts", std::size_t{0});
    d.phrase_length = t.value("phrase_length", 8);
    d.phrase_offset = t.value("phrase_offset", 0);
    if (t.contains("count_times_s")) {
      if (!t["count_times_s"].is_array())
        return at(source, "\"tempo.count_times_s\" is not an array of seconds");
      for (const json& v : t["count_times_s"]) {
        if (!v.is_number()) return at(source, "\"tempo.count_times_s\" holds a non-number; expected seconds");
        d.count_times_s.push_back(v.get<double>());
      }
    }
  } catch (const json::exception& ex) {
    return at(source, std::string("a field has the wrong type (") + ex.what() + "); " + k_expected);
  }
  if (!j.contains("boundaries")) return at(source, std::string("no \"boundaries\" array; ") + k_expected);
  auto b = read_boundaries(j["boundaries"], "boundaries", source);
  if (!b) return b.error();
  d.boundaries = std::move(*b);
  if (j.contains("automatic_boundaries")) {
    auto a = read_boundaries(j["automatic_boundaries"], "automatic_boundaries", source);
    if (!a) return a.error();
    d.automatic_boundaries = std::move(*a);
  } else {
    d.automatic_boundaries = d.boundaries;
  }
  d.parameters_json = j.contains("parameters") ? j["parameters"].dump() : "{}";
  // The dancecut method's per-count scores (diagnostics.count_scores); a non-number reads as NaN.
  if (j.contains("diagnostics") && j["diagnostics"].is_object() &&
      j["diagnostics"].contains("count_scores") && j["diagnostics"]["count_scores"].is_array()) {
    for (const json& v : j["diagnostics"]["count_scores"])
      d.count_scores.push_back(v.is_number() ? v.get<double>() : std::numeric_limits<double>::quiet_NaN());
  }
  d.text = j.dump();
  return d;
}

result<segments_document> read_segments_file(const std::filesystem::path& path) {
  if (status s = check_input_file(path, "a segments file (the output of dancecut segment --format json)"); !s)
    return std::move(s).take_error();
  std::ifstream in(path, std::ios::binary);
  if (!in) return error{error_code::io, path.string(), 0, 0, "cannot open the segments file for reading"};
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) return error{error_code::io, path.string(), 0, 0, "reading the segments file failed"};
  return parse_segments_json(ss.str(), path.string());
}

result<count_grid> segments_grid(const segments_document& d) {
  const auto fail = [&](std::string message) {
    return with_file(make_error(error_code::missing, std::move(message)), d.path);
  };
  if (d.frames == 0 || !(d.frame_time_s > 0.0)) {
    return fail(
        "no input.frames / input.frame_time_s to lay the count grid on; expected a file written by dancecut "
        "segment");
  }
  if (!d.count_times_s.empty()) {
    auto g =
        count_grid::from_beats(d.count_times_s, d.frame_time_s, d.frames, d.phrase_length, d.phrase_offset);
    if (!g) {
      error e = g.error();
      e.file = d.path;
      e.message = "tempo.count_times_s: " + e.message;
      return e;
    }
    return g;
  }
  if (!d.tempo.beats_file.empty()) {
    if (auto beats = read_beat_file(d.tempo.beats_file)) {
      if (auto g = count_grid::from_beats(*beats, d.frame_time_s, d.frames, d.phrase_length, d.phrase_offset))
        return g;
    }
  }
  if (d.tempo.start_s < 0.0 || !(d.mean_bpm > 0.0) || d.counts == 0) {
    return fail(
        "no tempo block to rebuild the count grid from (tempo.count_times_s, or tempo.start_s, "
        "tempo.mean_bpm "
        "and tempo.counts); give the tempo with --bpm and --start");
  }
  std::vector<double> times;
  for (std::size_t k = 0; k < d.counts; ++k)
    times.push_back(d.tempo.start_s + static_cast<double>(k) * 60.0 / d.mean_bpm);
  auto g = count_grid::from_beats(times, d.frame_time_s, d.frames, d.phrase_length, d.phrase_offset);
  if (!g) {
    error e = g.error();
    e.file = d.path;
    return e;
  }
  return g;
}

status check_segments_take(const segments_document& d, std::size_t frames, double frame_time_s,
                           std::string_view content_hash, std::string_view take_name) {
  const auto describe = [](std::size_t n, double ft, std::string_view hash) {
    std::ostringstream s;
    s << n << " frames at " << (ft > 0.0 ? 1.0 / ft : 0.0) << " fps";
    if (!hash.empty()) s << ", content " << hash;
    return s.str();
  };
  const bool same_frames = d.frames == frames;
  const bool same_time = std::abs(d.frame_time_s - frame_time_s) <= 1e-9 * std::max(1.0, frame_time_s);
  const bool same_hash = d.content_hash.empty() || content_hash.empty() || d.content_hash == content_hash;
  if (same_frames && same_time && same_hash) return ok_status();
  return with_file(
      make_error(error_code::usage, "made for another take: it was made for " +
                                        (d.input_path.empty() ? std::string("a take") : d.input_path) + " (" +
                                        describe(d.frames, d.frame_time_s, d.content_hash) + "), but " +
                                        std::string(take_name) + " has " +
                                        describe(frames, frame_time_s, same_hash ? "" : content_hash) +
                                        "; give the segments file made for this take, or segment it again"),
      d.path);
}

result<segmentation> segmentation_from_document(const segments_document& d, const count_grid& grid) {
  if (grid.num_frames() != d.frames || std::abs(grid.frame_time_s() - d.frame_time_s) > 1e-9) {
    return with_file(make_error(error_code::usage, "the count grid is not laid on the file's frames"),
                     d.path);
  }
  segmentation s;
  s.which = method_from_name(d.method).value_or(method::dancecut);
  for (const segments_boundary& b : d.boundaries) {
    if (b.count >= grid.size()) {
      return with_file(make_error(error_code::range, "boundary count " + std::to_string(b.count) +
                                                         " is outside the grid's counts 0.." +
                                                         std::to_string(grid.size() - 1)),
                       d.path);
    }
    if (!s.boundaries.empty() && s.boundaries.back().count >= b.count) {
      return with_file(make_error(error_code::value,
                                  "boundary count " + std::to_string(b.count) +
                                      " is not after the one before it; expected boundaries sorted by count"),
                       d.path);
    }
    boundary out;
    out.count = b.count;
    out.frame = grid.frame(b.count);
    out.time_s = grid.time_s(b.count);
    out.cues = b.cues;
    out.score = b.score;
    s.boundaries.push_back(out);
  }
  s.segments = segments_from_boundaries(s.boundaries, grid);
  return s;
}

}  // namespace dancecut
