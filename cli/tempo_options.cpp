#include "tempo_options.h"

#include "common.h"
#include "dancecut/bvh/reader.h"
#include "dancecut/tempo/rhythm.h"

namespace dancecut::cli {

void add_tempo_options(CLI::App& cmd, tempo_options& o) {
  cmd.add_option("--bpm", o.bpm, "Tempo in beats per minute (with --start: the paper's hand-set grid)");
  cmd.add_option("--start", o.start_s, "Time in seconds of count 0, the dance's first count");
  cmd.add_option("--beats", o.beats_path, "Beat times: one time in seconds per line, or an Audacity label track");
  cmd.add_option("--phrase", o.phrase, "Counts per phrase: 8 or 4")->default_val(8);
  cmd.add_option("--phrase-offset", o.phrase_offset, "Count index of the first phrase start (default 0)");
  cmd.add_option("--audio", o.audio_path, "Song (WAV, FLAC, OGG, MP3): estimate the beats from it");
  cmd.add_option("--audio-offset", o.audio_offset_s, "Song time in seconds at capture time 0")->default_val(0.0);
}

tempo_request to_request(const tempo_options& o) {
  tempo_request t;
  if (o.bpm != 0.0) t.bpm = o.bpm;
  if (o.start_s != -1.0) t.start_s = o.start_s;
  if (!o.beats_path.empty()) t.beats_path = o.beats_path;
  t.phrase_length = o.phrase;
  if (o.phrase_offset >= 0) t.phrase_offset = o.phrase_offset;
  if (!o.audio_path.empty()) t.audio_path = o.audio_path;
  t.audio_offset_s = o.audio_offset_s;
  return t;
}

void add_analysis_options(CLI::App& cmd, analysis_options& o) {
  feature_options& f = o.features;
  cmd.add_option("--joints", o.joints_path, "JSON file mapping roles to joint names, for unknown skeletons");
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
  d.m = unwrap(read_bvh_file(path));
  joint_mapping storage;
  if (load_mapping(a, storage) != nullptr) d.mapping = std::move(storage);
  const tempo_request request = to_request(t);
  if (auto s = request.validate(); !s) die(s.error());
  if (d.m.num_frames == 0) die(with_file(make_error(error_code::missing, "the motion has 0 frames; nothing to count"), d.m.source));
  dancecut::analysis_options ao;
  ao.features = a.features;
  counted_dance c = unwrap(dancecut::analyse_dance(d.m, ao, request, d.mapping_or_null()));
  d.roles = c.analysis.roles;
  d.features = std::move(*c.analysis.features);
  c.analysis.features.reset();
  d.tempo = std::move(c.tempo);
  d.analysis = std::move(c.analysis);
  return d;
}

segmentation segment_dance(const analysed_dance& d, const method_options& o) {
  segment_options so = o.segment;
  so.which = parse_method(o.method_name);
  return unwrap(segment(d.features, d.tempo.grid, so));
}

}  // namespace dancecut::cli
