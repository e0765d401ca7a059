// Renders the benchmark songs (the same generator as the unit tests, tests/unit/audio/
// render_test_audio.h) as 44.1 kHz WAV files plus their true beat times, for bench/tempo/run.sh.
// Usage: render_songs OUT_DIR
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "audio/render_test_audio.h"

namespace {

struct spec {
  const char* name;
  double bpm_start, bpm_end, duration_s, intro_s, swing, noise;
  bool drums;
};

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: render_songs OUT_DIR\n");
    return 2;
  }
  const std::filesystem::path out = argv[1];
  std::filesystem::create_directories(out);
  const spec specs[] = {
      {"drums_72", 72, 72, 30, 0, 0.5, 0, true},        {"drums_96", 96, 96, 30, 0, 0.5, 0, true},
      {"drums_120", 120, 120, 30, 0, 0.5, 0, true},     {"drums_130", 130, 130, 30, 0, 0.5, 0, true},
      {"drums_150", 150, 150, 30, 0, 0.5, 0, true},     {"drums_174", 174, 174, 30, 0, 0.5, 0, true},
      {"clicks_85", 85, 85, 30, 0, 0.5, 0, false},      {"clicks_130", 130, 130, 30, 0, 0.5, 0, false},
      {"swing_110", 110, 110, 30, 0, 0.667, 0, true},   {"swing_140", 140, 140, 30, 0, 0.667, 0, true},
      {"drift_118_126", 118, 126, 30, 0, 0.5, 0, true}, {"drift_100_92", 100, 92, 30, 0, 0.5, 0, true},
      {"intro5_128", 128, 128, 30, 5, 0.5, 0, true},    {"noisy_105", 105, 105, 30, 1, 0.5, 0.08, true},
  };
  for (const spec& s : specs) {
    dancecut::testing::test_song t;
    t.bpm_start = s.bpm_start;
    t.bpm_end = s.bpm_end;
    t.duration_s = s.duration_s;
    t.intro_s = s.intro_s;
    t.swing = s.swing;
    t.noise = s.noise;
    t.drums = s.drums;
    t.sample_rate_hz = 44100.0;
    const dancecut::testing::rendered_song r = dancecut::testing::render_test_song(t);
    const std::filesystem::path wav = out / (std::string(s.name) + ".wav");
    if (dancecut::status st = dancecut::write_wav(wav, r.clip); !st) {
      std::fprintf(stderr, "%s: %s\n", wav.c_str(), st.error().message.c_str());
      return 1;
    }
    std::ofstream beats(out / (std::string(s.name) + ".beats.txt"));
    for (double b : r.beats_s) beats << b << "\n";
  }
  return 0;
}
