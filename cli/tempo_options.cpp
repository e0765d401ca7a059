#include "tempo_options.h"

#include <cmath>
#include <iostream>
#include <sstream>

#include "common.h"
#include "options.h"
#include "dancecut/bvh/reader.h"
#include "dancecut/core/format.h"
#include "dancecut/tempo/rhythm.h"

namespace dancecut::cli {

namespace {

std::string num(double v) { return format_significant(v, 6); }

}  // namespace

void warn_if_unsure_tempo(const std::string& source, const rhythm_estimate& est) {
  if (!(est.bpm_origin.confidence < k_unsure_tempo_confidence)) return;
  std::cerr << "dancecut: warning: " << source << ": the tempo estimate is unsure ("
            << num(std::round(est.bpm * 10.0) / 10.0) << " BPM, confidence "
            << num(std::round(est.bpm_origin.confidence * 100.0) / 100.0) << " < " << k_unsure_tempo_confidence
            << "): give the tempo with --bpm BPM (and count 0 with --start SECONDS), or the song with --audio SONG\n";
}

void add_tempo_options(CLI::App& cmd, tempo_options& o) {
  add_number(cmd, "--bpm", o.bpm, {10.0, 1000.0, "BPM"}, "Tempo in beats per minute (with --start: the paper's hand-set grid)");
  add_number(cmd, "--start", o.start_s, {0.0, 86400.0, "s"}, "Time in seconds of count 0, the dance's first count");
  cmd.add_option("--beats", o.beats_path, "Beat times: one time in seconds per line, or an Audacity label track");
  add_choice(cmd, "--phrase", o.phrase, {4, 8}, "counts", "Counts per phrase");
  add_whole(cmd, "--phrase-offset", o.phrase_offset, 0, 63, "counts",
            "Count index of the first phrase start (default 0, or the estimator's)");
  cmd.add_option("--audio", o.audio_path, "Song (WAV, FLAC, OGG, MP3): estimate the beats from it");
  add_number(cmd, "--audio-offset", o.audio_offset_s, {-3600.0, 3600.0, "s"}, "Song time in seconds at capture time 0");
}

tempo_request to_request(const tempo_options& o) {
  tempo_request t;
  t.bpm = o.bpm;
  t.start_s = o.start_s;
  if (!o.beats_path.empty()) t.beats_path = o.beats_path;
  t.phrase_length = o.phrase;
  if (o.phrase_offset) t.phrase_offset = static_cast<int>(*o.phrase_offset);
  if (!o.audio_path.empty()) t.audio_path = o.audio_path;
  t.audio_offset_s = o.audio_offset_s;
  return t;
}

resolved_tempo resolve_tempo(const tempo_options& o, const motion& m, const joint_mapping* mapping) {
  const tempo_request request = to_request(o);
  check_in(request.validate(), m.source);
  dancecut::analysis_options ao;
  ao.want_features = false;
  ao.want_tempo_signals = request.estimates();
  const analysed_motion a = unwrap_in(analyse_motion(m, ao, mapping), m.source);
  return unwrap_in(dancecut::resolve_tempo(a, request), m.source);
}

// The ranges: the physical limits of each quantity, wide enough for any capture and narrow enough
// that the analysis stays bounded (a smoothing sigma is a kernel of sigma / frame time frames).
//   --symmetry-threshold  over 0 up to 180 deg (elbow angles differ by at most 180)
//   --alpha               0 to 5 s (the paper's 7 frames at 40 fps is 0.175 s; 5 s is two bars at 96 BPM)
//   --landing-speed       over 0 up to 100 leg lengths/s (a sprinter's foot peaks near 20)
//   --takeoff-accel       over 0 up to 10000 leg lengths/s^2
//   --lift-height         0 to 10 leg lengths
//   --effort-smoothing    0 to 5 s (Gaussian sigma; default 0.1 s)
void add_analysis_options(CLI::App& cmd, analysis_options& o) {
  feature_options& f = o.features;
  cmd.add_option("--joints", o.joints_path, "JSON file mapping roles to joint names, for unknown skeletons");
  add_number(cmd, "--symmetry-threshold", f.symmetry_threshold_deg, {0.0, 180.0, "deg", true},
             "Arms are symmetric when the elbow angles differ by less than this (degrees)");
  add_number(cmd, "--alpha", f.alpha_s, {0.0, 5.0, "s"}, "Symmetry runs shorter than this are noise (seconds; paper: 7 frames at 40 fps)");
  add_number(cmd, "--landing-speed", f.contact.landing_speed_leg_per_s, {0.0, 100.0, "leg/s", true},
             "A toe lands when its speed falls under this (leg lengths per second)");
  add_number(cmd, "--takeoff-accel", f.contact.takeoff_accel_leg_per_s2, {0.0, 10000.0, "leg/s^2", true},
             "A toe takes off when its acceleration rises over this (leg lengths per second^2)");
  add_number(cmd, "--lift-height", f.contact.lift_height_leg, {0.0, 10.0, "leg"},
             "A take-off counts only when the toe rises this high above the floor (leg lengths)");
  add_number(cmd, "--effort-smoothing", f.effort_smoothing_s, {0.0, 5.0, "s"}, "Gaussian sigma of the Weight Effort smoothing (seconds)");
  cmd.add_flag("--include-reference-pose", f.include_reference_pose,
               "Analyse the leading reference pose (T-pose frame) too");
}

// The ranges are the library's (segment_options' check_options): --beta 0 to 0.5 beats (half a
// beat moves a candidate to the nearer count either way), --even-tolerance 0 to under 1 beat,
// --score-threshold 0 to 100 (a count's score is a sum of cue weights, each at most a few).
void add_method_options(CLI::App& cmd, method_options& o) {
  std::string names;
  for (method m : all_methods()) names += (names.empty() ? "" : ", ") + std::string(method_name(m));
  cmd.add_option("--method", o.method_name, "Segmentation method: " + names)->default_val(o.method_name);
  add_number(cmd, "--beta", o.segment.beta_beats, {0.0, 0.5, "beats"}, "Candidates within this many beats of a count move onto it");
  add_number(cmd, "--even-tolerance", o.segment.even_tolerance_beats, {0.0, 1.0, "beats", false, true},
             "Landing intervals are equal when they differ by at most this many beats");
  add_number(cmd, "--score-threshold", o.segment.score_threshold, {0.0, 100.0, ""},
             "dancecut method: a count becomes a boundary when its score reaches this");
  add_number(cmd, "--body-cue-weight", o.segment.body_cue_weight, {0.0, 10.0, ""},
             "dancecut method: score of a body cue (level, turn, travel, isolation) changing by one step; "
             "0 = off (docs/segmentation.md 4)");
  add_number(cmd, "--lead-switch-weight", o.segment.lead_switch_weight, {0.0, 10.0, ""},
             "dancecut method: score of a leading-foot switch (the same foot landing twice in a row after "
             "alternating feet); 0 = off");
  add_number(
      cmd, "--arm-shape-weight", o.segment.arm_shape_weight, {0.0, 10.0, ""},
      "dancecut method: score of the arms' 2-count trajectory changing by one step (a new figure of the "
      "same symmetry); 0 = off (docs/segmentation.md 4)");
  add_number(
      cmd, "--foot-pattern-weight", o.segment.foot_pattern_weight, {0.0, 10.0, ""},
      "dancecut method: score of the feet's 2-count stepping pattern changing by one step; 0 = off, the "
      "default chosen with --arm-shape-weight");
  add_number(cmd, "--landing-pattern-weight", o.segment.landing_pattern_weight, {0.0, 10.0, ""},
             "dancecut method: score of each foot's landings over 2 counts changing by one step (a landing "
             "left unmatched against the 2 counts before: a feet-only unit change); 0 = off "
             "(docs/segmentation.md 4)");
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

void check_mapping(const motion& m, const joint_mapping* mapping) {
  if (mapping) check_in(check_joint_mapping(m.skeleton, *mapping), m.source);
}

namespace {

analysed_dance read_dance(const std::string& path, const analysis_options& a) {
  analysed_dance d;
  d.m = read_motion(path, &d.warnings);
  joint_mapping storage;
  if (load_mapping(a, storage) != nullptr) d.mapping = std::move(storage);
  check_mapping(d.m, d.mapping_or_null());
  return d;
}

}  // namespace

analysed_dance analyse_motion(const std::string& path, const analysis_options& a) {
  analysed_dance d = read_dance(path, a);
  dancecut::analysis_options ao;
  ao.features = a.features;
  dancecut::analysed_motion am = unwrap_in(dancecut::analyse_motion(d.m, ao, d.mapping_or_null()), d.m.source);
  d.roles = am.roles;
  d.features = std::move(*am.features);
  am.features.reset();
  d.analysis = std::move(am);
  return d;
}

analysed_dance analyse_dance(const std::string& path, const analysis_options& a, const tempo_options& t) {
  analysed_dance d = read_dance(path, a);
  const tempo_request request = to_request(t);
  check_in(request.validate(), d.m.source);
  dancecut::analysis_options ao;
  ao.features = a.features;
  counted_dance c = unwrap_in(dancecut::analyse_dance(d.m, ao, request, d.mapping_or_null()), d.m.source);
  d.roles = c.analysis.roles;
  d.features = std::move(*c.analysis.features);
  c.analysis.features.reset();
  d.tempo = std::move(c.tempo);
  d.analysis = std::move(c.analysis);
  if (d.tempo.estimate && !t.bpm) warn_if_unsure_tempo(d.m.source, *d.tempo.estimate);
  return d;
}

segmentation segment_dance(const analysed_dance& d, const method_options& o) {
  segment_options so = o.segment;
  so.which = parse_method(o.method_name);
  return unwrap_in(segment(d.features, d.tempo.grid, so), d.m.source);
}

}  // namespace dancecut::cli
