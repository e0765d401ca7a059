#include "dancecut/segment/report.h"

#include <charconv>
#include <cstdio>
#include <string>

#include <nlohmann/json.hpp>

#include "dancecut/core/format.h"

namespace dancecut {

namespace {

std::string join_cues(std::uint32_t cues, const char* sep) {
  std::string s;
  for (std::string_view n : cue_names(cues)) {
    if (!s.empty()) s += sep;
    s += n;
  }
  return s.empty() ? "-" : s;
}

// v with `decimals` digits after the point.
std::string fixed(double v, int decimals) { return format_fixed(v, decimals); }

nlohmann::ordered_json parameters_json(const feature_set& f, const segmentation& s) {
  const feature_options& fo = f.options;
  const segment_options& so = s.options;
  nlohmann::ordered_json features = {
      {"symmetry_threshold_deg", fo.symmetry_threshold_deg},
      {"alpha_s", fo.alpha_s},
      {"alpha_frames", f.alpha_frames},
      {"landing_speed_leg_per_s", fo.contact.landing_speed_leg_per_s},
      {"takeoff_accel_leg_per_s2", fo.contact.takeoff_accel_leg_per_s2},
      {"lift_height_leg", fo.contact.lift_height_leg},
      {"landing_max_height_leg", fo.contact.landing_max_height_leg},
      {"speed_smoothing_s", fo.speed_smoothing_s},
      {"floor_percentile", fo.floor_percentile},
      {"effort_smoothing_s", fo.effort_smoothing_s},
      {"effort_minima_half_window_s", fo.effort_minima_half_window_s},
      {"include_reference_pose", fo.include_reference_pose},
  };
  nlohmann::ordered_json seg = {
      {"beta_beats", so.beta_beats},
      {"landing_merge_beats", so.landing_merge_beats},
      {"even_tolerance_beats", so.even_tolerance_beats},
  };
  if (s.which == method::dancecut) {
    seg["novelty_window_counts"] = so.novelty_window_counts;
    seg["novelty_weight"] = so.novelty_weight;
    seg["foot_novelty_weight"] = so.foot_novelty_weight;
    seg["symmetry_weight"] = so.symmetry_weight;
    seg["rhythm_weight"] = so.rhythm_weight;
    seg["effort_weight"] = so.effort_weight;
    seg["even_penalty"] = so.even_penalty;
    seg["odd_count_penalty"] = so.odd_count_penalty;
    seg["score_threshold"] = so.score_threshold;
    seg["min_gap_counts"] = so.min_gap_counts;
    seg["body_window_counts"] = so.body_window_counts;
    seg["level_step_leg"] = so.level_step_leg;
    seg["turn_step_deg"] = so.turn_step_deg;
    seg["travel_step_body_per_count"] = so.travel_step_body_per_count;
    seg["sway_step_leg"] = so.sway_step_leg;
    seg["twist_step_deg"] = so.twist_step_deg;
    seg["tilt_step_deg"] = so.tilt_step_deg;
    seg["kick_step_leg"] = so.kick_step_leg;
    seg["foot_rhythm_step_leg_per_s"] = so.foot_rhythm_step_leg_per_s;
    seg["body_cue_weight"] = so.body_cue_weight;
    seg["body_dead_zone"] = so.body_dead_zone;
    seg["footwork_weight"] = so.footwork_weight;
    seg["body_persistence"] = so.body_persistence;
    seg["body_cue_cap"] = so.body_cue_cap;
    seg["body_texture_factor"] = so.body_texture_factor;
    seg["body_texture_held_min"] = so.body_texture_held_min;
    seg["lead_switch_weight"] = so.lead_switch_weight;
    seg["lead_switch_max_counts"] = so.lead_switch_max_counts;
    seg["lead_switch_short_counts"] = so.lead_switch_short_counts;
    seg["lead_switch_interval_tolerance_counts"] = so.lead_switch_interval_tolerance_counts;
    seg["lead_switch_cancels_even"] = so.lead_switch_cancels_even;
    seg["pose_window_counts"] = so.pose_window_counts;
    seg["pose_samples_per_count"] = so.pose_samples_per_count;
    seg["foot_phase_offset_counts"] = so.foot_phase_offset_counts;
    seg["arm_shape_step_leg"] = so.arm_shape_step_leg;
    seg["foot_pattern_step_leg"] = so.foot_pattern_step_leg;
    seg["foot_lift_step_leg"] = so.foot_lift_step_leg;
    seg["arm_motion_step_leg_per_count"] = so.arm_motion_step_leg_per_count;
    seg["arm_shape_weight"] = so.arm_shape_weight;
    seg["foot_pattern_weight"] = so.foot_pattern_weight;
    seg["pose_texture_factor"] = so.pose_texture_factor;
    seg["pose_texture_percentile"] = so.pose_texture_percentile;
    seg["arm_shape_texture_onset_leg"] = so.arm_shape_texture_onset_leg;
    seg["foot_lift_texture_factor"] = so.foot_lift_texture_factor;
    seg["foot_lift_texture_percentile"] = so.foot_lift_texture_percentile;
    seg["arm_motion_texture_factor"] = so.arm_motion_texture_factor;
    seg["select_by_sum"] = so.select_by_sum;
    seg["landing_pattern_weight"] = so.landing_pattern_weight;
    seg["landing_pattern_step_landings"] = so.landing_pattern_step_landings;
    seg["landing_pattern_tolerance_counts"] = so.landing_pattern_tolerance_counts;
    seg["landing_pattern_speed_leg_per_s"] = so.landing_pattern_speed_leg_per_s;
    seg["landing_pattern_height_leg"] = so.landing_pattern_height_leg;
    seg["landing_pattern_takeoff_accel_leg_per_s2"] = so.landing_pattern_takeoff_accel_leg_per_s2;
    seg["landing_pattern_touchdown_height_leg"] = so.landing_pattern_touchdown_height_leg;
    seg["landing_pattern_texture_factor"] = so.landing_pattern_texture_factor;
    seg["landing_pattern_texture_percentile"] = so.landing_pattern_texture_percentile;
    if (!s.body.score.empty()) {
      seg["arm_shape_step_used_leg"] = s.body.arm_shape_step_used_leg;
      seg["foot_pattern_step_used_leg"] = s.body.foot_pattern_step_used_leg;
      seg["foot_lift_step_used_leg"] = s.body.foot_lift_step_used_leg;
      seg["arm_motion_step_used_leg_per_count"] = s.body.arm_motion_step_used_leg;
      seg["landing_pattern_step_used_landings"] = s.body.landing_pattern_step_used;
    }
  }
  return {{"features", features}, {"segment", seg}};
}

}  // namespace

std::string_view tempo_kind_name(tempo_kind k) {
  switch (k) {
    case tempo_kind::manual: return "manual";
    case tempo_kind::beats: return "beats";
    case tempo_kind::estimated: return "estimated";
    case tempo_kind::estimated_audio: return "estimated_audio";
  }
  return "manual";
}

std::string segmentation_parameters_json(const feature_set& f, const segmentation& s) {
  return parameters_json(f, s).dump();
}

void write_segmentation_text(std::ostream& out, const segmentation& s, const feature_set& f, const count_grid& g,
                             const report_context& ctx) {
  out << "# " << ctx.input_path << ": " << f.num_frames << " frames at " << fixed(1.0 / f.frame_time_s, 3)
      << " fps";
  if (f.first_frame > 0) out << " (frame 0 is a reference pose, left out)";
  out << "\n# tempo: " << fixed(ctx.tempo.bpm, 3) << " BPM, count 0 at " << fixed(g.time_s(0), 3) << " s, "
      << g.size() << " counts, phrases of " << g.phrase_length() << " (" << ctx.tempo.description << ")\n";
  out << "# method: " << method_name(s.which) << ", " << s.boundaries.size() << " boundaries, " << s.segments.size()
      << " segments\n";
  out << "#  seg  counts       labels        frames        time (s)          cues\n";
  std::size_t i = 0;
  for (const segment_span& sp : s.segments) {
    char line[256];
    std::snprintf(line, sizeof line, "%6zu  %4zu-%-4zu  %6s-%-6s  %5lld-%-6lld  %8s-%-8s  %s\n", ++i,
                  sp.start_count, sp.end_count, g.label(sp.start_count).c_str(), g.label(sp.end_count).c_str(),
                  static_cast<long long>(sp.start_frame), static_cast<long long>(sp.end_frame), fixed(sp.start_s, 3).c_str(), fixed(sp.end_s, 3).c_str(),
                  join_cues(sp.cues, "+").c_str());
    out << line;
  }
}

void write_segmentation_json(std::ostream& out, const segmentation& s, const feature_set& f, const count_grid& g,
                             const report_context& ctx) {
  nlohmann::ordered_json j;
  j["format"] = k_segments_format;
  j["version"] = k_segments_format_version;
  j["source"] = "automatic";
  j["input"] = {
      {"path", ctx.input_path},
      {"frames", f.num_frames},
      {"frame_time_s", f.frame_time_s},
      {"fps", 1.0 / f.frame_time_s},
      {"first_analysed_frame", f.first_frame},
      {"reference_pose", {{"present", f.reference.present}, {"frame", f.reference.frame}, {"reason", f.reference.reason}}},
      {"joint_convention", f.roles_convention},
      {"leg_length", f.body.leg_length},
      {"floor_height", f.floor_height},
      {"unit_guess", f.body.unit_guess},
  };
  if (!ctx.content_hash.empty()) j["input"]["content_hash"] = ctx.content_hash;
  if (!ctx.warnings.empty()) j["input"]["warnings"] = ctx.warnings;
  nlohmann::ordered_json tempo = {
      {"source", std::string(tempo_kind_name(ctx.tempo.kind))},
      {"description", ctx.tempo.description},
      {"bpm", ctx.tempo.bpm},
      {"start_s", g.time_s(0)},
      {"mean_bpm", g.bpm()},
      {"counts", g.size()},
      {"phrase_length", g.phrase_length()},
      {"phrase_offset", g.phrase_offset()},
      {"count_times_s", g.times_s()},
  };
  if (!g.phrase_starts().empty()) tempo["phrase_starts"] = g.phrase_starts();  // 4-count shifts: explicit starts
  if (!ctx.tempo.beats_file.empty()) tempo["beats_file"] = ctx.tempo.beats_file;
  if (ctx.tempo.tempo_confidence) tempo["tempo_confidence"] = *ctx.tempo.tempo_confidence;
  if (ctx.tempo.phase_confidence) tempo["phase_confidence"] = *ctx.tempo.phase_confidence;
  if (ctx.tempo.shift_min_confidence) tempo["shift_min_confidence"] = *ctx.tempo.shift_min_confidence;
  j["tempo"] = tempo;
  j["method"] = std::string(method_name(s.which));
  j["parameters"] = parameters_json(f, s);
  auto bs = nlohmann::ordered_json::array();
  for (const boundary& b : s.boundaries) {
    auto cues = nlohmann::ordered_json::array();
    for (std::string_view n : cue_names(b.cues)) cues.push_back(std::string(n));
    bs.push_back({{"count", b.count},
                  {"label", g.label(b.count)},
                  {"frame", b.frame},
                  {"time_s", b.time_s},
                  {"cues", cues},
                  {"score", b.score}});
  }
  j["boundaries"] = bs;
  auto ss = nlohmann::ordered_json::array();
  for (const segment_span& sp : s.segments)
    ss.push_back({{"start_count", sp.start_count},
                  {"end_count", sp.end_count},
                  {"start_label", g.label(sp.start_count)},
                  {"end_label", g.label(sp.end_count)},
                  {"length_counts", sp.end_count - sp.start_count},
                  {"start_frame", sp.start_frame},
                  {"end_frame", sp.end_frame},
                  {"start_s", sp.start_s},
                  {"end_s", sp.end_s}});
  j["segments"] = ss;
  auto lands = nlohmann::ordered_json::array();
  for (const landing& l : s.landings) {
    nlohmann::ordered_json lj = {{"frame", l.frame},
                                 {"time_s", l.time_s},
                                 {"foot", l.foot == 0 ? "left" : l.foot == 1 ? "right" : "both"},
                                 {"count", l.count >= 0 ? nlohmann::ordered_json(l.count) : nlohmann::ordered_json()},
                                 {"even", l.even}};
    lands.push_back(lj);
  }
  nlohmann::ordered_json diag = {
      {"symmetry_candidates", s.symmetry_candidates},
      {"removed_counts", s.removed_counts},
      {"symmetry_switch_frames", f.symmetry_switches},
      {"effort_minimum_frames", f.effort_minima},
      {"landings", lands},
  };
  if (!s.count_scores.empty()) diag["count_scores"] = s.count_scores;
  if (!s.body.arm_shape_leg.empty()) {
    diag["arm_shape_change_leg"] = s.body.arm_shape_leg;
    diag["foot_pattern_change_leg"] = s.body.foot_pattern_leg;
    diag["foot_lift_change_leg"] = s.body.foot_lift_leg;
    diag["arm_motion_change_leg_per_count"] = s.body.arm_motion_leg;
    diag["landing_pattern_change_landings"] = s.body.landing_pattern_landings;
  }
  j["diagnostics"] = diag;
  out << j.dump(2) << "\n";
}

void write_segmentation_csv(std::ostream& out, const segmentation& s, const count_grid& g) {
  out << "count,label,frame,time_s,cues,score\n";
  for (const boundary& b : s.boundaries)
    out << b.count << ',' << g.label(b.count) << ',' << b.frame << ',' << fixed(b.time_s, 6) << ','
        << join_cues(b.cues, "+") << ',' << fixed(b.score, 4) << '\n';
}

void write_segmentation_audacity(std::ostream& out, const segmentation& s, const count_grid& g) {
  for (const segment_span& sp : s.segments)
    out << fixed(sp.start_s, 6) << '\t' << fixed(sp.end_s, 6) << '\t' << g.label(sp.start_count) << '-'
        << g.label(sp.end_count) << ' ' << join_cues(sp.cues, "+") << '\n';
}

}  // namespace dancecut
