// JSON and text forms of a rhythm_estimate (docs/formats/tempo-json.md).
#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "dancecut/tempo/rhythm.h"

namespace dancecut {
namespace {

double round_to(double v, double step) { return std::round(v / step) * step; }

nlohmann::ordered_json origin_json(const estimate_origin& o) {
  nlohmann::ordered_json j;
  j["confidence"] = round_to(o.confidence, 1e-3);
  j["source"] = estimate_origin_text(o);
  return j;
}

}  // namespace

std::string_view estimate_source_name(estimate_source s) {
  switch (s) {
    case estimate_source::motion:
      return "motion";
    case estimate_source::audio:
      return "audio";
    case estimate_source::given:
      return "given";
    case estimate_source::prior:
      return "prior";
  }
  return "motion";
}

std::string estimate_origin_text(const estimate_origin& o) {
  return std::string(estimate_source_name(o.source)) + o.detail;
}

std::string rhythm_estimate_json(const rhythm_estimate& e, int indent) {
  nlohmann::ordered_json j;
  j["format"] = "dancecut-tempo";
  j["version"] = 1;
  j["estimated"] = true;
  j["bpm"] = round_to(e.bpm, 1e-3);
  j["bpm_origin"] = origin_json(e.bpm_origin);
  j["beat_period_s"] = e.bpm > 0.0 ? round_to(60.0 / e.bpm, 1e-6) : 0.0;
  j["dance_start_s"] = round_to(e.dance_start_s, 1e-4);
  j["dance_start_origin"] = origin_json(e.dance_start_origin);
  j["count0_s"] = round_to(e.count0_s, 1e-4);
  j["count0_origin"] = origin_json(e.count0_origin);
  j["phrase_offset_beats"] = e.phrase_offset_beats;
  j["phrase_origin"] = origin_json(e.phrase_origin);
  j["shift_found"] = !e.shifts.empty();
  nlohmann::ordered_json shifts = nlohmann::ordered_json::array();
  for (const phrase_shift& s : e.shifts) {
    shifts.push_back({{"beat_index", s.beat_index}, {"time_s", round_to(s.time_s, 1e-4)},
                      {"confidence", round_to(s.confidence, 1e-3)}});
  }
  j["shifts"] = shifts;
  nlohmann::ordered_json starts = nlohmann::ordered_json::array();
  for (std::size_t b : e.phrase_start_beats) starts.push_back(b);
  j["phrase_start_beats"] = starts;
  nlohmann::ordered_json phrase_times = nlohmann::ordered_json::array();
  for (std::size_t b : e.phrase_start_beats) {
    if (b < e.beat_times_s.size()) phrase_times.push_back(round_to(e.beat_times_s[b], 1e-4));
  }
  j["phrase_start_times_s"] = phrase_times;
  nlohmann::ordered_json beats = nlohmann::ordered_json::array();
  for (double t : e.beat_times_s) beats.push_back(round_to(t, 1e-4));
  j["beat_times_s"] = beats;
  nlohmann::ordered_json strength = nlohmann::ordered_json::array();
  for (double s : e.beat_strength) strength.push_back(round_to(s, 1e-3));
  j["beat_strength"] = strength;
  nlohmann::ordered_json cands = nlohmann::ordered_json::array();
  for (std::size_t i = 0; i < e.tempo_candidates_bpm.size(); ++i) {
    cands.push_back({{"bpm", round_to(e.tempo_candidates_bpm[i], 1e-3)},
                     {"score", i < e.tempo_candidate_scores.size() ? round_to(e.tempo_candidate_scores[i], 1e-4) : 0.0}});
  }
  j["tempo_candidates"] = cands;
  if (e.sync.checked) {
    j["sync"] = {{"given_offset_s", round_to(e.sync.given_offset_s, 1e-4)},
                 {"residual_offset_s", round_to(e.sync.residual_offset_s, 1e-4)},
                 {"suggested_offset_s", round_to(e.sync.suggested_offset_s, 1e-4)},
                 {"motion_bpm", round_to(e.sync.motion_bpm, 1e-3)},
                 {"audio_bpm", round_to(e.sync.audio_bpm, 1e-3)},
                 {"tempo_agrees", e.sync.tempo_agrees},
                 {"phase_agrees", e.sync.phase_agrees},
                 {"note", e.sync.note}};
  }
  nlohmann::ordered_json params = nlohmann::ordered_json::object();
  for (const auto& [name, value] : e.parameters) params[name] = value;
  j["parameters"] = params;
  j["notes"] = e.notes;
  return j.dump(indent);
}

std::string rhythm_estimate_text(const rhythm_estimate& e) {
  std::ostringstream out;
  char buf[256];
  std::snprintf(buf, sizeof buf, "tempo        %.2f BPM  (confidence %.2f, %s)\n", e.bpm,
                e.bpm_origin.confidence, estimate_origin_text(e.bpm_origin).c_str());
  out << buf;
  std::snprintf(buf, sizeof buf, "dance start  %.3f s  (confidence %.2f, %s)\n", e.dance_start_s,
                e.dance_start_origin.confidence, estimate_origin_text(e.dance_start_origin).c_str());
  out << buf;
  std::snprintf(buf, sizeof buf, "count 0      %.3f s  (confidence %.2f, %s)\n", e.count0_s,
                e.count0_origin.confidence, estimate_origin_text(e.count0_origin).c_str());
  out << buf;
  std::snprintf(buf, sizeof buf, "phrase       count 1 at beat %zu", e.phrase_offset_beats);
  out << buf;
  if (e.phrase_offset_beats < e.beat_times_s.size()) {
    std::snprintf(buf, sizeof buf, " (%.3f s)", e.beat_times_s[e.phrase_offset_beats]);
    out << buf;
  }
  std::snprintf(buf, sizeof buf, "  (confidence %.2f, %s)\n", e.phrase_origin.confidence,
                estimate_origin_text(e.phrase_origin).c_str());
  out << buf;
  if (e.shifts.empty()) {
    out << "4-count shift none\n";
  }
  for (const phrase_shift& s : e.shifts) {
    std::snprintf(buf, sizeof buf, "4-count shift at beat %zu (%.3f s, confidence %.2f)\n", s.beat_index, s.time_s,
                  s.confidence);
    out << buf;
  }
  if (e.sync.checked) {
    std::snprintf(buf, sizeof buf, "sync         audio %.2f BPM, motion %.2f BPM, residual %+.3f s, suggested offset %.3f s\n",
                  e.sync.audio_bpm, e.sync.motion_bpm, e.sync.residual_offset_s, e.sync.suggested_offset_s);
    out << buf;
    if (!e.sync.note.empty()) out << "             " << e.sync.note << "\n";
  }
  std::snprintf(buf, sizeof buf, "beats        %zu", e.beat_times_s.size());
  out << buf;
  for (std::size_t i = 0; i < e.beat_times_s.size() && i < 16; ++i) {
    std::snprintf(buf, sizeof buf, " %.3f", e.beat_times_s[i]);
    out << buf;
  }
  if (e.beat_times_s.size() > 16) out << " ...";
  out << "\n";
  for (const std::string& n : e.notes) out << "note         " << n << "\n";
  return out.str();
}

}  // namespace dancecut
