#include "tempo_options.h"

#include <cmath>
#include <sstream>

#include "common.h"
#include "dancecut/io/motion_file.h"
#include "dancecut/tempo/rhythm.h"
#include "motion_input.h"

namespace dancecut::cli {

namespace {

std::string num(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

// The tempo estimator's hook: everything specific to include/dancecut/tempo/ stays here.
resolved_tempo estimate(const tempo_options& o, const motion& m, const joint_mapping* mapping) {
  rhythm_options ro;
  ro.mapping = mapping;
  ro.audio_offset_s = o.audio_offset_s;
  if (o.bpm > 0.0) ro.known_bpm = o.bpm;
  if (o.start_s >= 0.0) ro.known_count0_s = o.start_s;
  result<rhythm_estimate> r = o.audio_path.empty() ? estimate_rhythm(m, ro)
                                                   : estimate_rhythm_combined(m, o.audio_path, ro);
  if (!r) {
    error e = r.error();
    e.message = "could not estimate the tempo (" + e.message +
                "); give it by hand with --bpm BPM --start SECONDS, or --beats FILE";
    die(std::move(e));
  }
  const rhythm_estimate& est = *r;
  const int offset = o.phrase_offset >= 0 ? o.phrase_offset : static_cast<int>(est.phrase_offset_beats);
  resolved_tempo out;
  if (o.bpm > 0.0 && o.start_s >= 0.0) {
    out.grid = unwrap(count_grid::from_tempo(o.bpm, o.start_s, m.frame_time_s, m.num_frames, o.phrase, offset));
  } else {
    result<count_grid> g = count_grid::from_beats(est.beat_times_s, m.frame_time_s, m.num_frames, o.phrase, offset);
    if (!g) {
      error e = g.error();
      e.message = "the estimated beats do not make a count grid (" + e.message +
                  "); give the tempo by hand with --bpm BPM --start SECONDS";
      die(std::move(e));
    }
    out.grid = std::move(*g);
  }
  out.source.kind = o.audio_path.empty() ? "estimated" : "estimated_audio";
  out.source.bpm = o.bpm > 0.0 ? o.bpm : est.bpm;
  out.source.start_s = out.grid.time_s(0);
  out.source.tempo_confidence = est.bpm_origin.confidence;
  out.source.phase_confidence = est.count0_origin.confidence;
  std::string d = "estimated from the " + std::string(o.audio_path.empty() ? "motion" : "song and the motion");
  if (o.bpm > 0.0) d += " with --bpm " + num(o.bpm);
  if (o.start_s >= 0.0) d += " with --start " + num(o.start_s);
  d += ": " + num(std::round(est.bpm * 100.0) / 100.0) + " BPM (confidence " +
       num(std::round(est.bpm_origin.confidence * 100.0) / 100.0) + "), count 0 at " +
       num(std::round(out.grid.time_s(0) * 1000.0) / 1000.0) + " s";
  out.source.description = d;
  return out;
}

}  // namespace

void add_tempo_options(CLI::App& cmd, tempo_options& o) {
  cmd.add_option("--bpm", o.bpm, "Tempo in beats per minute (with --start: the paper's hand-set grid)");
  cmd.add_option("--start", o.start_s, "Time in seconds of count 0, the dance's first count");
  cmd.add_option("--beats", o.beats_path, "Beat times: one time in seconds per line, or an Audacity label track");
  cmd.add_option("--phrase", o.phrase, "Counts per phrase: 8 or 4")->default_val(8);
  cmd.add_option("--phrase-offset", o.phrase_offset, "Count index of the first phrase start (default 0)");
  cmd.add_option("--audio", o.audio_path, "Song (WAV, FLAC, OGG, MP3): estimate the beats from it");
  cmd.add_option("--audio-offset", o.audio_offset_s, "Song time in seconds at capture time 0")->default_val(0.0);
}

resolved_tempo resolve_tempo(const tempo_options& o, const motion& m, const joint_mapping* mapping) {
  if (o.phrase != 8 && o.phrase != 4) die_usage("--phrase must be 8 or 4, found " + std::to_string(o.phrase));
  if (!o.beats_path.empty() && (o.bpm != 0.0 || o.start_s >= 0.0 || !o.audio_path.empty()))
    die_usage("--beats gives the counts by itself; leave out --bpm, --start and --audio with it");
  if (o.bpm != 0.0 && !(o.bpm > 0.0 && o.bpm <= 1000.0 && std::isfinite(o.bpm)))
    die_usage("--bpm must be a tempo in (0, 1000] beats per minute, found " + num(o.bpm));
  if (o.start_s != -1.0 && !(o.start_s >= 0.0 && std::isfinite(o.start_s)))
    die_usage("--start must be a time >= 0 s, found " + num(o.start_s));
  if (m.num_frames == 0) {
    error e = make_error(error_code::missing, "the motion has 0 frames; nothing to count");
    e.file = m.source;
    die(std::move(e));
  }
  const int offset = o.phrase_offset >= 0 ? o.phrase_offset : 0;
  if (!o.beats_path.empty()) {
    std::vector<double> beats = unwrap(read_beat_file(o.beats_path));
    resolved_tempo out;
    result<count_grid> g = count_grid::from_beats(std::move(beats), m.frame_time_s, m.num_frames, o.phrase, offset);
    if (!g) {
      error e = g.error();
      if (e.file.empty()) e.file = o.beats_path;
      die(std::move(e));
    }
    out.grid = std::move(*g);
    out.source.kind = "beats";
    out.source.beats_file = o.beats_path;
    out.source.bpm = out.grid.bpm();
    out.source.start_s = out.grid.time_s(0);
    out.source.description = "--beats " + o.beats_path + " (" + std::to_string(out.grid.size()) + " beats in the motion)";
    return out;
  }
  if (o.bpm > 0.0 && o.start_s >= 0.0 && o.audio_path.empty()) {
    resolved_tempo out;
    result<count_grid> g = count_grid::from_tempo(o.bpm, o.start_s, m.frame_time_s, m.num_frames, o.phrase, offset);
    if (!g) {
      error e = g.error();
      e.file = m.source;
      die(std::move(e));
    }
    out.grid = std::move(*g);
    out.source.kind = "manual";
    out.source.bpm = o.bpm;
    out.source.start_s = o.start_s;
    out.source.description = "--bpm " + num(o.bpm) + " --start " + num(o.start_s);
    return out;
  }
  return estimate(o, m, mapping);
}

void add_analysis_options(CLI::App& cmd, analysis_options& o) {
  feature_options& f = o.features;
  cmd.add_option("--joints", o.joints_path, "JSON file mapping roles to joint names, for unknown skeletons");
  add_motion_input_options(cmd, o.read);
  cmd.add_option("--symmetry-threshold", f.symmetry_threshold_deg,
                 "Arms are symmetric when the elbow angles differ by less than this (degrees)")
      ->default_val(f.symmetry_threshold_deg);
  cmd.add_option("--alpha", f.alpha_s, "Symmetry runs shorter than this are noise (seconds; paper: 7 frames at 40 fps)")
      ->default_val(f.alpha_s);
  cmd.add_option("--landing-speed", f.contact.landing_speed_leg_per_s,
                 "A toe lands when its speed falls under this (leg lengths per second)")
      ->default_val(f.contact.landing_speed_leg_per_s);
  cmd.add_option("--takeoff-accel", f.contact.takeoff_accel_leg_per_s2,
                 "A toe takes off when its acceleration rises over this (leg lengths per second^2)")
      ->default_val(f.contact.takeoff_accel_leg_per_s2);
  cmd.add_option("--lift-height", f.contact.lift_height_leg,
                 "A take-off counts only when the toe rises this high above the floor (leg lengths)")
      ->default_val(f.contact.lift_height_leg);
  cmd.add_option("--effort-smoothing", f.effort_smoothing_s, "Gaussian sigma of the Weight Effort smoothing (seconds)")
      ->default_val(f.effort_smoothing_s);
  cmd.add_flag("--include-reference-pose", f.include_reference_pose,
               "Analyse the leading reference pose (T-pose frame) too");
}

void add_method_options(CLI::App& cmd, method_options& o) {
  std::string names;
  for (method m : all_methods()) names += (names.empty() ? "" : ", ") + std::string(method_name(m));
  cmd.add_option("--method", o.method_name, "Segmentation method: " + names)->default_val(o.method_name);
  cmd.add_option("--beta", o.segment.beta_beats, "Candidates within this many beats of a count move onto it")
      ->default_val(o.segment.beta_beats);
  cmd.add_option("--even-tolerance", o.segment.even_tolerance_beats,
                 "Landing intervals are equal when they differ by at most this many beats")
      ->default_val(o.segment.even_tolerance_beats);
  cmd.add_option("--score-threshold", o.segment.score_threshold,
                 "dancecut method: a count becomes a boundary when its score reaches this")
      ->default_val(o.segment.score_threshold);
}

method parse_method(const std::string& name) {
  if (auto m = method_from_name(name)) return *m;
  std::string names;
  for (method m : all_methods()) names += (names.empty() ? "" : ", ") + std::string(method_name(m));
  die_usage("unknown --method \"" + name + "\"; expected one of " + names);
}

const joint_mapping* load_mapping(const analysis_options& o, joint_mapping& storage) {
  if (o.joints_path.empty()) return nullptr;
  storage = unwrap(read_joint_mapping(o.joints_path));
  return &storage;
}

analysed_dance analyse_dance(const std::string& path, const analysis_options& a, const tempo_options& t) {
  analysed_dance d;
  d.m = unwrap(read_motion(path, a.read));
  joint_mapping storage;
  if (load_mapping(a, storage) != nullptr) d.mapping = std::move(storage);
  d.roles = find_body_roles(d.m.skeleton, d.mapping_or_null());
  d.features = unwrap(extract_features(d.m, a.features, &d.roles));
  d.tempo = resolve_tempo(t, d.m, d.mapping_or_null());
  return d;
}

segmentation segment_dance(const analysed_dance& d, const method_options& o) {
  segment_options so = o.segment;
  so.which = parse_method(o.method_name);
  return unwrap(segment(d.features, d.tempo.grid, so));
}

}  // namespace dancecut::cli
