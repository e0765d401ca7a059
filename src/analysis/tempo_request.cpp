// From a tempo request to a count grid (include/dancecut/analysis/tempo_request.h).
#include "dancecut/analysis/tempo_request.h"

#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "dancecut/core/format.h"

namespace dancecut {
namespace {

// Numbers in descriptions and messages as the CLI prints them (core/format.h).
std::string num(double v) { return format_significant(v, 6); }

std::string rounded(double v, double step) { return num(std::round(v / step) * step); }

result<resolved_tempo> from_beat_file(const analysed_motion& a, const tempo_request& t) {
  const std::string path = t.beats_path->string();
  result<std::vector<double>> beats = read_beat_file(*t.beats_path);
  if (!beats) return with_file(std::move(beats).take_error(), path);
  result<count_grid> g =
      count_grid::from_beats(std::move(*beats), a.frame_time_s, a.num_frames, t.phrase_length, t.phrase_offset.value_or(0));
  if (!g) return with_file(std::move(g).take_error(), path);
  resolved_tempo out;
  out.grid = std::move(*g);
  out.source.kind = tempo_kind::beats;
  out.source.beats_file = path;
  out.source.bpm = out.grid.bpm();
  out.source.start_s = out.grid.time_s(0);
  out.source.description = "--beats " + path + " (" + std::to_string(out.grid.size()) + " beats in the motion)";
  return out;
}

result<resolved_tempo> estimated(const analysed_motion& a, const tempo_request& t) {
  rhythm_options ro = t.rhythm;
  ro.audio_offset_s = t.audio_offset_s;
  if (t.bpm) ro.known_bpm = *t.bpm;
  if (t.start_s) ro.known_count0_s = *t.start_s;
  result<rhythm_estimate> r = t.audio_path ? estimate_rhythm_combined(a, *t.audio_path, ro) : estimate_rhythm(a, ro);
  if (!r) {
    error e = std::move(r).take_error();
    e.message = "could not estimate the tempo (" + e.message +
                "); give it by hand with --bpm BPM --start SECONDS, or --beats FILE";
    return e;
  }
  resolved_tempo out;
  if (t.bpm && t.start_s) {
    const int offset = t.phrase_offset.value_or(static_cast<int>(r->phrase_offset_beats));
    result<count_grid> g = count_grid::from_tempo(*t.bpm, *t.start_s, a.frame_time_s, a.num_frames, t.phrase_length, offset);
    if (!g) return with_file(std::move(g).take_error(), a.source);
    out.grid = std::move(*g);
  } else {
    result<count_grid> g =
        count_grid_from_estimate(*r, a.frame_time_s, a.num_frames, t.phrase_length, t.phrase_offset, t.shift_min_confidence);
    if (!g) {
      error e = std::move(g).take_error();
      e.message = "the estimated beats do not make a count grid (" + e.message +
                  "); give the tempo by hand with --bpm BPM --start SECONDS";
      return e;
    }
    out.grid = std::move(*g);
  }
  out.source.kind = t.audio_path ? tempo_kind::estimated_audio : tempo_kind::estimated;
  out.source.bpm = t.bpm ? *t.bpm : r->bpm;
  out.source.start_s = out.grid.time_s(0);
  out.source.tempo_confidence = r->bpm_origin.confidence;
  out.source.phase_confidence = r->count0_origin.confidence;
  out.source.shift_min_confidence = t.shift_min_confidence;
  std::string d = "estimated from the " + std::string(t.audio_path ? "song and the motion" : "motion");
  if (t.bpm) d += " with --bpm " + num(*t.bpm);
  if (t.start_s) d += " with --start " + num(*t.start_s);
  d += ": " + rounded(r->bpm, 0.01) + " BPM (confidence " + rounded(r->bpm_origin.confidence, 0.01) + "), count 0 at " +
       rounded(out.grid.time_s(0), 0.001) + " s";
  out.source.description = d;
  out.estimate = std::move(*r);
  return out;
}

}  // namespace

status tempo_request::validate() const {
  if (phrase_length != 8 && phrase_length != 4)
    return make_error(error_code::usage, "--phrase must be 8 or 4, found " + std::to_string(phrase_length));
  if (beats_path && (bpm || start_s || audio_path))
    return make_error(error_code::usage, "--beats gives the counts by itself; leave out --bpm, --start and --audio with it");
  if (bpm && !(*bpm > 0.0 && *bpm <= 1000.0 && std::isfinite(*bpm)))
    return make_error(error_code::usage, "--bpm must be a tempo in (0, 1000] beats per minute, found " + num(*bpm));
  if (start_s && !(*start_s >= 0.0 && std::isfinite(*start_s)))
    return make_error(error_code::usage, "--start must be a time >= 0 s, found " + num(*start_s));
  if (phrase_offset && *phrase_offset < 0)
    return make_error(error_code::usage, "--phrase-offset must be a count index >= 0, found " + std::to_string(*phrase_offset));
  if (!(shift_min_confidence >= 0.0 && shift_min_confidence <= 1.0))
    return make_error(error_code::value, "shift_min_confidence must be a confidence in [0, 1], found " + num(shift_min_confidence));
  if (!std::isfinite(audio_offset_s))
    return make_error(error_code::usage, "--audio-offset must be a finite time in seconds");
  return rhythm.validate();
}

result<count_grid> count_grid_from_estimate(const rhythm_estimate& e, double frame_time_s, std::size_t num_frames,
                                            int phrase_length, std::optional<int> phrase_offset,
                                            double shift_min_confidence) {
  // from_beats keeps the beats inside the motion: the estimate's beat indices move down by the
  // beats dropped before capture time 0.
  std::size_t dropped = 0;
  while (dropped < e.beat_times_s.size() && e.beat_times_s[dropped] < 0.0) ++dropped;
  const auto to_count = [&](std::size_t beat) { return beat >= dropped ? beat - dropped : 0; };
  std::size_t first_start = e.phrase_offset_beats;  // the first phrase start inside the motion
  while (first_start < dropped) first_start += 8;
  const int offset = phrase_offset.value_or(static_cast<int>(to_count(first_start)));
  result<count_grid> g = count_grid::from_beats(e.beat_times_s, frame_time_s, num_frames, phrase_length, offset);
  if (!g || phrase_offset || phrase_length != 8) return g;
  // 8-count phrases from the first start, restarting at every confident shift.
  std::vector<std::size_t> restarts = {static_cast<std::size_t>(offset)};
  for (const phrase_shift& s : e.shifts) {
    if (s.confidence < shift_min_confidence || s.beat_index < dropped) continue;
    const std::size_t k = to_count(s.beat_index);
    if (k > restarts.back() && k < g->size()) restarts.push_back(k);
  }
  if (restarts.size() == 1) return g;
  std::vector<std::size_t> starts;
  for (std::size_t r = 0; r < restarts.size(); ++r) {
    const std::size_t end = r + 1 < restarts.size() ? restarts[r + 1] : g->size();
    for (std::size_t k = restarts[r]; k < end; k += 8) starts.push_back(k);
  }
  return g->with_phrase_starts(std::move(starts));
}

result<resolved_tempo> resolve_tempo(const analysed_motion& a, const tempo_request& t) {
  if (auto s = t.validate(); !s) return s.error();
  if (a.num_frames == 0) return with_file(make_error(error_code::missing, "the motion has 0 frames; nothing to count"), a.source);
  if (t.beats_path) return from_beat_file(a, t);
  if (t.bpm && t.start_s && !t.audio_path) {
    result<count_grid> g =
        count_grid::from_tempo(*t.bpm, *t.start_s, a.frame_time_s, a.num_frames, t.phrase_length, t.phrase_offset.value_or(0));
    if (!g) return with_file(std::move(g).take_error(), a.source);
    resolved_tempo out;
    out.grid = std::move(*g);
    out.source.kind = tempo_kind::manual;
    out.source.bpm = *t.bpm;
    out.source.start_s = *t.start_s;
    out.source.description = "--bpm " + num(*t.bpm) + " --start " + num(*t.start_s);
    return out;
  }
  return estimated(a, t);
}

result<counted_dance> analyse_dance(const motion& m, const analysis_options& options, const tempo_request& t,
                                    const joint_mapping* mapping) {
  if (auto s = t.validate(); !s) return s.error();
  analysis_options o = options;
  o.want_tempo_signals = t.estimates();
  result<analysed_motion> a = analyse_motion(m, o, mapping);
  if (!a) return std::move(a).take_error();
  result<resolved_tempo> r = resolve_tempo(*a, t);
  if (!r) return std::move(r).take_error();
  return counted_dance{std::move(*a), std::move(*r)};
}

}  // namespace dancecut
