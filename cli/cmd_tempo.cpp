// dancecut tempo [FILE.bvh] [--audio SONG] [--audio-offset S] [--format text|json]: tempo, beats,
// dance start and phrase phase estimated from the motion, the song, or both (docs/tempo.md; JSON:
// docs/formats/tempo-json.md).
#include <iostream>
#include <optional>
#include <string>

#include "common.h"
#include "options.h"
#include "tempo_options.h"
#include "dancecut/bvh/reader.h"
#include "dancecut/core/format.h"
#include "dancecut/skeleton/body.h"
#include "dancecut/tempo/rhythm.h"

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
  std::optional<double> bpm;
  bool no_shifts = false;
};

void run_tempo(const tempo_cli_options& o) {
  if (o.path.empty() && o.audio.empty()) die_usage("tempo: give a BVH file, --audio SONG, or both");
  if (o.format != "text" && o.format != "json") die_usage("tempo: --format is '" + o.format + "'; expected text or json");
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
  rhythm_estimate e;
  if (o.path.empty()) {
    e = unwrap(estimate_rhythm_from_audio(o.audio, ro));
  } else {
    const motion m = read_motion(o.path);
    if (ro.mapping) check_in(check_joint_mapping(m.skeleton, mapping), o.path);
    e = o.audio.empty() ? unwrap_in(estimate_rhythm(m, ro), o.path)
                        : unwrap_in(estimate_rhythm_combined(m, o.audio, ro), o.path);
  }
  if (!o.bpm) warn_if_unsure_tempo(o.path.empty() ? o.audio : o.path, e);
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
  sub->add_option("file", o->path,
                  "Motion file: BVH, FBX, glTF, Collada, or VMD with --model (optional with --audio)");
  sub->add_option("--audio", o->audio, "Song (WAV, FLAC, OGG or MP3) to track beats in");
  add_number(*sub, "--audio-offset", o->audio_offset_s, {-3600.0, 3600.0, "s"}, "Song time (s) at capture time 0");
  sub->add_option("--format", o->format, "Output format: text or json (format dancecut-tempo, docs/formats/tempo-json.md)")
      ->default_val("text");
  sub->add_option("-o,--output", o->output, "Write to this file (atomically) instead of standard output");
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
