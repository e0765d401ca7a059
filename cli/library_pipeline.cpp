#include "library_pipeline.h"

#include <fstream>
#include <iterator>
#include <new>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>

#include "common.h"
#include "dancecut/bvh/reader.h"
#include "dancecut/core/content_hash.h"
#include "dancecut/core/input_file.h"
#include "dancecut/core/parallel.h"
#include "dancecut/features/feature_set.h"
#include "dancecut/segment/report.h"
#include "dancecut/segment/segmentation.h"

namespace dancecut::cli {

namespace {

const char* axis_name(axis a) { return a == axis::x ? "x" : a == axis::y ? "y" : "z"; }

struct analysis {
  motion m;
  std::optional<joint_mapping> mapping;
  body_roles roles;
  feature_set features;
  resolved_tempo tempo;
};

}  // namespace

motion motion_from_bytes(const std::string& path, const std::string& bytes, unsigned threads) {
  if (motion_format_of(path) != motion_format::bvh) return read_motion_file(path, threads).m;
  bvh_read_options ro;
  ro.threads = threads;
  motion m = unwrap(parse_bvh(bytes, path, ro));
  apply_fps_override(m);
  return m;
}

namespace {

// The steps of cli::analyse_dance, from bytes in memory (the bytes hashed are the bytes analysed);
// `hash` is content_hash(bytes), computed once by the caller.
analysis analyse(const std::string& path, const std::string& bytes, const std::string& hash,
                 const take_options& o) {
  analysis a;
  std::optional<thread_budget> share;
  if (o.threads > 0) share.emplace(o.threads);
  a.m = motion_from_bytes(path, bytes, o.threads);
  joint_mapping storage;
  if (load_mapping(o.analysis, storage) != nullptr) a.mapping = std::move(storage);
  const joint_mapping* mp = a.mapping ? &*a.mapping : nullptr;
  dancecut::analysis_options ao;
  ao.features = o.analysis.features;
  if (o.segments) {
    // The cut and its counts come from the file: no tempo to estimate.
    const segments_document& doc = *o.segments;
    // A file written before XXH3 is checked with the FNV-1a hash it records.
    const hash_algorithm recorded = content_hash_algorithm(doc.content_hash);
    const std::string same_kind =
        recorded == content_hash_algorithm(hash) ? hash : content_hash(bytes, recorded);
    check_in(check_segments_take(doc, a.m.num_frames, a.m.frame_time_s, same_kind, path), path);
    ao.want_tempo_signals = false;
    analysed_motion am = unwrap_in(analyse_motion(a.m, ao, mp), a.m.source);
    a.roles = am.roles;
    a.features = std::move(*am.features);
    a.tempo.grid = unwrap_in(segments_grid(doc), doc.path);
    a.tempo.source = doc.tempo;
    a.tempo.source.description = std::string(doc.edited() ? "edited segments " : "segments ") + doc.path +
                                 " (" + doc.tempo.description + ")";
    return a;
  }
  // One analysis of the take (analysis/tempo_request.h analyse_dance), as cli::analyse_dance.
  const tempo_request request = to_request(o.tempo);
  check_in(request.validate(), a.m.source);
  counted_dance c = unwrap_in(dancecut::analyse_dance(a.m, ao, request, mp), a.m.source);
  a.roles = c.analysis.roles;
  a.features = std::move(*c.analysis.features);
  a.tempo = std::move(c.tempo);
  return a;
}

}  // namespace

std::string read_whole_file(const std::string& path) {
  // Through the one input opener: a folder is said, and the file is an input no output may replace.
  return unwrap(read_input_file(path, "a BVH file"));
}

std::string take_parameters_json(const take_options& o) {
  nlohmann::ordered_json j;
  j["descriptor_version"] = k_descriptor_version;
  const auto opt = [](const auto& v) { return v ? nlohmann::ordered_json(*v) : nlohmann::ordered_json(); };
  j["tempo"] = {{"bpm", opt(o.tempo.bpm)},
                {"start_s", opt(o.tempo.start_s)},
                {"beats", o.tempo.beats_path},
                {"phrase", o.tempo.phrase},
                {"phrase_offset", opt(o.tempo.phrase_offset)},
                {"audio", o.tempo.audio_path},
                {"audio_offset_s", o.tempo.audio_offset_s}};
  if (!o.tempo.beats_path.empty()) {
    std::ifstream in(o.tempo.beats_path, std::ios::binary);
    const std::string b((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    j["tempo"]["beats_hash"] = fnv1a64_hex(b);
  }
  // Every feature and segmentation option, as `segment --format json` lists them (one list to
  // keep up to date: report.cpp); the frame-rate-derived values are left at 0 here.
  feature_set f;
  f.options = o.analysis.features;
  segmentation sg;
  sg.options = o.methods.segment;
  sg.which = parse_method(o.methods.method_name);
  j["method"] = o.methods.method_name;
  j["joints"] = o.analysis.joints_path;
  j["analysis"] = nlohmann::ordered_json::parse(segmentation_parameters_json(f, sg));
  // FNV-1a, as before XXH3: the parameters (and their hash) of a library indexed earlier stay the same.
  if (o.segments)
    j["segments"] = {{"source", o.segments->origin},
                     {"hash", content_hash(o.segments->text, hash_algorithm::fnv1a64)}};
  return j.dump();
}

analysed_take analyse_take(const std::string& path, const std::string& bytes, const std::string& hash,
                           const take_options& o) {
  analysed_take out;
  take_record& t = out.take;
  t.path = path;
  t.content_hash = content_hash_digits(hash);
  t.size_bytes = static_cast<std::int64_t>(bytes.size());
  t.dancecut_version = version_string();
  const auto fail = [&](std::string message) {
    t.status = "failed";
    t.error = std::move(message);
    out.segments.clear();
    return out;
  };
  try {
    const analysis a = analyse(path, bytes, hash, o);
    const count_grid& g = a.tempo.grid;
    t.frames = static_cast<std::int64_t>(a.m.num_frames);
    t.fps = a.m.fps();
    t.duration_s = a.m.duration_s();
    t.skeleton_signature = skeleton_signature(a.m.skeleton);
    t.joint_convention = std::string(convention_name(a.roles.convention));
    t.body_height = a.features.body.height;
    t.leg_length = a.features.body.leg_length;
    t.unit_guess = a.features.body.unit_guess;
    t.up_axis = axis_name(a.features.body.up);
    t.bpm = a.tempo.source.bpm;
    t.tempo_source = std::string(tempo_kind_name(a.tempo.source.kind));
    t.tempo_description = a.tempo.source.description;
    t.tempo_confidence = a.tempo.source.tempo_confidence;
    t.phase_confidence = a.tempo.source.phase_confidence;
    t.count0_s = a.tempo.source.start_s;
    t.phrase_length = g.phrase_length();
    t.num_counts = static_cast<int>(g.size());
    t.phrase_offset = g.phrase_offset();
    t.count_times = g.times_s();
    if (g.size() < static_cast<std::size_t>(g.phrase_length()) + 1) {
      std::ostringstream m;
      m << path << ": too short for one phrase: " << g.size() << " counts at " << g.bpm() << " BPM ("
        << a.m.duration_s() << " s), a phrase is " << g.phrase_length() << " counts";
      return fail(m.str());
    }
    segmentation s;
    if (o.segments) {
      s = unwrap_in(segmentation_from_document(*o.segments, g), o.segments->path);
      t.analysis_parameters = o.segments->parameters_json;
      t.cut_source = o.segments->edited() ? k_cut_edited : k_cut_file;
      t.segments_document = o.segments->text;
    } else {
      segment_options so = o.methods.segment;
      so.which = parse_method(o.methods.method_name);
      s = unwrap(segment(a.features, g, so));
      t.analysis_parameters = segmentation_parameters_json(a.features, s);
    }
    std::vector<unit_descriptor> d = unwrap(describe_units(a.m, a.roles, a.features, g, s));
    for (std::size_t i = 0; i < s.segments.size(); ++i) {
      const segment_span& sp = s.segments[i];
      segment_record r;
      r.position = static_cast<int>(i);
      r.start_count = static_cast<std::int64_t>(sp.start_count);
      r.end_count = static_cast<std::int64_t>(sp.end_count);
      r.start_label = g.label(sp.start_count);
      r.end_label = g.label(sp.end_count);
      r.start_frame = sp.start_frame;
      r.end_frame = sp.end_frame;
      r.start_s = sp.start_s;
      r.end_s = sp.end_s;
      for (std::string_view c : cue_names(sp.cues)) r.cues += (r.cues.empty() ? "" : ",") + std::string(c);
      for (const boundary& b : s.boundaries)
        if (b.count == sp.start_count) r.score = b.score;
      r.dancecut_version = t.dancecut_version;
      r.descriptor = std::move(d[i]);
      out.segments.push_back(std::move(r));
    }
  } catch (const command_failed& f) {
    error e = f.err;
    if (e.file.empty()) e.file = path;
    return fail(e.describe());
  } catch (const std::bad_alloc&) {
    return fail(path + ": out of memory");
  }
  return out;
}

unit_descriptor analyse_query(const std::string& path, const take_options& o) {
  const std::string bytes = read_whole_file(path);
  const analysis a = analyse(path, bytes, content_hash(bytes), o);
  const count_grid& g = a.tempo.grid;
  if (g.size() < 2) die(make_error(error_code::missing, path + ": the clip spans less than one count"));
  return unwrap(describe_span(a.m, a.roles, a.features, g, 0, g.size() - 1));
}

take_record find_take(const library_db& db, const std::string& t) {
  std::optional<take_record> r = unwrap(db.take_by_path(t));
  if (!r) {
    char* end = nullptr;
    const long long id = std::strtoll(t.c_str(), &end, 10);
    if (end != t.c_str() && *end == '\0') r = unwrap(db.take_by_id(id));
  }
  if (!r)
    die_usage("the library has no take \"" + t +
              "\" (give its id or path as `dancecut library list` shows them)");
  return *r;
}

}  // namespace dancecut::cli
