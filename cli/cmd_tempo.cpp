// dancecut tempo [FILE.bvh] [--audio SONG] [--audio-offset S] [--format text|json]: tempo, beats,
// dance start and phrase phase estimated from the motion, the song, or both (docs/tempo.md; JSON:
// docs/formats/tempo-json.md).
#include <iostream>
#include <optional>
#include <string>

#include "common.h"
#include "dancecut/io/motion_file.h"
#include "dancecut/skeleton/body.h"
#include "dancecut/tempo/rhythm.h"
#include "motion_input.h"

namespace dancecut::cli {
namespace {

struct tempo_cli_options {
  std::string path;
  std::string audio;
  double audio_offset_s = 0.0;
  std::string format = "text";
  std::string output;
  std::string joints;
  double min_bpm = 60.0;
  double max_bpm = 200.0;
  double bpm = 0.0;
  bool no_shifts = false;
  motion_read_options read;
};

void run_tempo(const tempo_cli_options& o) {
  if (o.path.empty() && o.audio.empty()) die_usage("tempo: give a BVH file, --audio SONG, or both");
  if (o.format != "text" && o.format != "json") die_usage("tempo: --format is '" + o.format + "'; expected text or json");
  if (!(o.min_bpm > 0.0) || !(o.max_bpm > o.min_bpm * 2.0)) {
    die_usage("tempo: --min-bpm " + std::to_string(o.min_bpm) + " and --max-bpm " + std::to_string(o.max_bpm) +
              ": expected 0 < min and max > 2 x min (the search must span an octave)");
  }
  if (o.bpm < 0.0) die_usage("tempo: --bpm must be > 0");
  rhythm_options ro;
  ro.min_bpm = o.min_bpm;
  ro.max_bpm = o.max_bpm;
  ro.audio_offset_s = o.audio_offset_s;
  ro.detect_phrase_shifts = !o.no_shifts;
  if (o.bpm > 0.0) ro.known_bpm = o.bpm;
  joint_mapping mapping;
  if (!o.joints.empty()) {
    mapping = unwrap(read_joint_mapping(o.joints));
    ro.mapping = &mapping;
  }
  rhythm_estimate e;
  if (o.path.empty()) {
    e = unwrap(estimate_rhythm_from_audio(o.audio, ro));
  } else {
    const motion m = unwrap(read_motion(o.path, o.read));
    e = o.audio.empty() ? unwrap(estimate_rhythm(m, ro)) : unwrap(estimate_rhythm_combined(m, o.audio, ro));
  }
  write_output(o.output, [&](std::ostream& out) {
    if (o.format == "json") {
      out << rhythm_estimate_json(e, 2) << "\n";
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
  sub->add_option("file", o->path, "Motion file: BVH, FBX, glTF or Collada (optional with --audio)");
  add_motion_input_options(*sub, o->read);
  sub->add_option("--audio", o->audio, "Song (WAV, FLAC, OGG or MP3) to track beats in");
  sub->add_option("--audio-offset", o->audio_offset_s, "Song time (s) at capture time 0")->default_val(0.0);
  sub->add_option("--format", o->format, "Output format: text or json (format dancecut-tempo, docs/formats/tempo-json.md)")
      ->default_val("text");
  sub->add_option("-o,--output", o->output, "Write to this file (atomically) instead of standard output");
  sub->add_option("--joints", o->joints, "JSON file mapping roles to joint names, for unknown skeletons");
  sub->add_option("--min-bpm", o->min_bpm, "Slowest tempo searched, BPM")->default_val(60.0);
  sub->add_option("--max-bpm", o->max_bpm, "Fastest tempo searched, BPM")->default_val(200.0);
  sub->add_option("--bpm", o->bpm, "Known tempo, BPM: skip the search, still track beats and phrases");
  sub->add_flag("--no-shifts", o->no_shifts, "Do not look for 4-count shifts of the 8-count grid");
  sub->callback([o] { run_tempo(*o); });
}

}  // namespace dancecut::cli
