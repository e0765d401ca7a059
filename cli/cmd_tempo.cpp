// dancecut tempo [FILE] [--audio SONG] [--audio-offset S] [--format text|json|csv|audacity]
// [--envelope-out FILE.csv]: tempo, beats, dance start and phrase phase estimated from the motion,
// the song, or both (docs/tempo.md; JSON: docs/formats/tempo-json.md; the beats as CSV or an
// Audacity label track and the onset envelope: docs/formats/annotations.md).
#include <cmath>
#include <iostream>
#include <optional>
#include <string>

#include "common.h"
#include "dancecut/analysis/tempo_request.h"
#include "dancecut/audio/audio_file.h"
#include "dancecut/audio/onset_strength.h"
#include "dancecut/core/format.h"
#include "dancecut/io/annotations.h"
#include "dancecut/skeleton/body.h"
#include "dancecut/tempo/onset_envelope.h"
#include "dancecut/tempo/rhythm.h"
#include "options.h"
#include "tempo_options.h"

namespace dancecut::cli {
namespace {

struct tempo_cli_options {
  std::string path;
  std::string audio;
  double audio_offset_s = 0.0;
  std::string format;  // text, json, csv, audacity; empty: from -o's extension, else text
  std::string output;
  std::string envelope_out;
  std::string joints;
  double min_bpm = 60.0;
  double max_bpm = 200.0;
  std::optional<double> bpm;
  bool no_shifts = false;
};

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// The beats' count labels ("phrase.count", as the count grid labels them), on a grid of 1 ms frames
// when there is no motion (the labels do not depend on the frame time).
std::vector<std::string> beat_labels(const rhythm_estimate& e, double frame_time_s, std::size_t num_frames) {
  if (e.beat_times_s.empty()) return {};
  if (num_frames == 0) {
    frame_time_s = 1e-3;
    num_frames = static_cast<std::size_t>(std::ceil((e.beat_times_s.back() + 1.0) / frame_time_s));
  }
  const count_grid g = unwrap(count_grid_from_estimate(e, frame_time_s, num_frames));
  std::vector<std::string> labels;
  for (double t : e.beat_times_s) {
    // A beat outside the grid (before capture time 0, with --audio-offset) has no count.
    const std::size_t k = g.size() ? g.nearest_count(t) : 0;
    labels.push_back(g.size() && std::abs(g.time_s(k) - t) < 1e-9 ? g.label(k) : std::string());
  }
  return labels;
}

// The onset envelope as CSV "time_s,strength" (capture time, shortest exact numbers).
void write_envelope_csv(std::ostream& out, const novelty_envelope& env, double shift_s) {
  out << "time_s,strength\n";
  for (std::size_t i = 0; i < env.values.size(); ++i) {
    out << format_number(env.time_of(i) - shift_s) << "," << format_number(env.values[i]) << "\n";
  }
}

void run_tempo(const tempo_cli_options& o) {
  if (o.path.empty() && o.audio.empty()) die_usage("tempo: give a motion file, --audio SONG, or both");
  std::string format = o.format;
  if (format.empty()) {
    format = ends_with(o.output, ".json")                                    ? "json"
             : ends_with(o.output, ".csv")                                   ? "csv"
             : ends_with(o.output, ".txt") || ends_with(o.output, ".labels") ? "audacity"
                                                                             : "text";
  }
  if (format != "text" && format != "json" && format != "csv" && format != "audacity")
    die_usage("tempo: --format is '" + format + "'; expected text, json, csv or audacity");
  if (!(o.max_bpm > o.min_bpm * 2.0)) {
    die_usage("tempo: --min-bpm " + format_number(o.min_bpm) + " and --max-bpm " + format_number(o.max_bpm) +
              ": expected --max-bpm over 2 x --min-bpm (the search must span an octave)");
  }
  rhythm_options ro;
  ro.min_bpm = o.min_bpm;
  ro.max_bpm = o.max_bpm;
  ro.audio_offset_s = o.audio_offset_s;
  ro.detect_phrase_shifts = !o.no_shifts;
  ro.known_bpm = o.bpm;
  joint_mapping mapping;
  if (!o.joints.empty()) {
    mapping = unwrap(read_joint_mapping(o.joints));
    ro.mapping = &mapping;
  }
  check(ro.validate());
  rhythm_estimate e;
  novelty_envelope envelope;      // for --envelope-out
  double envelope_shift_s = 0.0;  // song time - capture time of the envelope's clock
  double frame_time_s = 0.0;
  std::size_t num_frames = 0;
  if (o.path.empty()) {
    e = unwrap(estimate_rhythm_from_audio(o.audio, ro));
    if (!o.envelope_out.empty()) {
      envelope = analyse_onsets(unwrap(read_audio(o.audio))).onset;  // song time
      envelope_shift_s = o.audio_offset_s;
    }
  } else {
    const motion m = read_motion(o.path);
    if (ro.mapping) check_in(check_joint_mapping(m.skeleton, mapping), o.path);
    frame_time_s = m.frame_time_s;
    num_frames = m.num_frames;
    dancecut::analysis_options ao;
    ao.want_features = false;
    const analysed_motion am = unwrap_in(analyse_motion(m, ao, ro.mapping), o.path);
    e = o.audio.empty() ? unwrap_in(estimate_rhythm(am, ro), o.path)
                        : unwrap_in(estimate_rhythm_combined(am, o.audio, ro), o.path);
    if (!o.envelope_out.empty()) envelope = unwrap_in(motion_onset_envelope(am, ro), o.path);
  }
  if (!o.bpm) warn_if_unsure_tempo(o.path.empty() ? o.audio : o.path, e);
  if (!o.envelope_out.empty()) {
    write_output(o.envelope_out,
                 [&](std::ostream& out) { write_envelope_csv(out, envelope, envelope_shift_s); });
  }
  std::vector<std::string> labels;
  if (format == "csv" || format == "audacity") labels = beat_labels(e, frame_time_s, num_frames);
  write_output(o.output, [&](std::ostream& out) {
    if (format == "json") {
      out << rhythm_estimate_json(e, 2) << "\n";
    } else if (format == "csv") {
      write_times_csv(out, e.beat_times_s, labels, "strength", e.beat_strength);
    } else if (format == "audacity") {
      write_audacity_labels(out, e.beat_times_s, labels);
    } else {
      out << rhythm_estimate_text(e);
    }
  });
}

}  // namespace

void register_tempo(CLI::App& app) {
  auto o = std::make_shared<tempo_cli_options>();
  auto* sub = app.add_subcommand("tempo",
                                 "Estimate tempo (BPM), beats, the dance start, count 0 and the 8-count phrase phase\n"
                                 "from the motion, the song (--audio), or both");
  sub->add_option("file", o->path,
                  "Motion file: BVH, FBX, glTF, Collada, or VMD with --model (optional with --audio)");
  sub->add_option("--audio", o->audio, "Song (WAV, FLAC, OGG or MP3) to track beats in");
  add_number(*sub, "--audio-offset", o->audio_offset_s, {-3600.0, 3600.0, "s"}, "Song time (s) at capture time 0");
  sub->add_option(
      "--format", o->format,
      "Output format: text, json (format dancecut-tempo, docs/formats/tempo-json.md), csv (the beats: "
      "index,time_s,label,strength) or audacity (the beats as an Audacity label track, labelled "
      "phrase.count); default: from -o's extension (.json, .csv, .txt or .labels), else text");
  sub->add_option("-o,--output", o->output, "Write to this file (atomically) instead of standard output");
  sub->add_option(
      "--envelope-out", o->envelope_out,
      "Also write the onset envelope the tempo is found on as CSV time_s,strength (capture time; the "
      "motion's at 100 Hz, or the song's spectral flux with --audio alone; docs/formats/annotations.md)");
  sub->add_option("--joints", o->joints, "JSON file mapping roles to joint names, for unknown skeletons");
  // Tempo ranges: music is 20 to 400 BPM in practice (a search of 10..20 BPM would look for
  // beats 3 to 6 s apart); the lags searched are 60 / BPM seconds, so the fastest tempo bounds the
  // search's size. --bpm is the count grid's range, as in the analysing commands.
  add_number(*sub, "--min-bpm", o->min_bpm, {10.0, 200.0, "BPM"}, "Slowest tempo searched");
  add_number(*sub, "--max-bpm", o->max_bpm, {20.0, 1000.0, "BPM"}, "Fastest tempo searched (over 2 x --min-bpm)");
  add_number(*sub, "--bpm", o->bpm, {10.0, 1000.0, "BPM"}, "Known tempo: skip the search, still track beats and phrases");
  sub->add_flag("--no-shifts", o->no_shifts, "Do not look for 4-count shifts of the 8-count grid");
  sub->callback([o] { run_tempo(*o); });
}

}  // namespace dancecut::cli
