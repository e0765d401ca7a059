// format_read_bench FILE.bvh [OTHER_MOTION_FILE...] [benchmark flags]: the time to read one take
// in each motion format, through read_motion (io/motion_file.h).
//
//   BM_ReadMotion/bvh      the BVH (from disk, page cache warm)
//   BM_ReadMotion/gltf     the same take written as glTF 2.0 binary by write_motion_assimp
//   BM_ReadMotion/<file>   each other file given (an FBX or Collada export from another tool:
//                          assimp 5.2.5 does not read back its own FBX and Collada exports of a
//                          take, docs/formats/motion-files.md, so none is made here)
// Every read includes the file's I/O and, for the assimp formats, assimp's import and our sampling
// onto the flat skeleton. Counters: frames/s and the file's MB.
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "dancecut/io/motion_export.h"
#include "dancecut/io/motion_file.h"

namespace {

namespace fs = std::filesystem;

void read_file(benchmark::State& state, const fs::path& p) {
  std::size_t frames = 0;
  for (auto _ : state) {
    auto m = dancecut::read_motion(p);
    if (!m) {
      state.SkipWithError(m.error().describe().c_str());
      break;
    }
    frames = m->num_frames;
    benchmark::DoNotOptimize(m->values.data());
  }
  state.counters["frames/s"] =
      benchmark::Counter(static_cast<double>(frames), benchmark::Counter::kIsIterationInvariantRate);
  state.counters["MB"] = static_cast<double>(fs::file_size(p)) / 1e6;
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  std::vector<fs::path> files;
  for (int i = 1; i < argc; ++i) files.emplace_back(argv[i]);
  if (files.empty()) {
    std::fprintf(stderr, "usage: format_read_bench FILE.bvh [OTHER_MOTION_FILE...] [benchmark flags]\n");
    return 2;
  }
  auto m = dancecut::read_motion(files[0]);
  if (!m) {
    std::fprintf(stderr, "%s\n", m.error().describe().c_str());
    return 2;
  }
  const fs::path dir = fs::temp_directory_path() / ("dancecut_format_bench_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path glb = dir / "take.glb";
  if (auto s = dancecut::write_motion_assimp(glb, *m, {0, m->num_frames}, dancecut::motion_format::gltf);
      !s) {
    std::fprintf(stderr, "%s\n", s.error().describe().c_str());
    return 1;
  }
  benchmark::RegisterBenchmark("BM_ReadMotion/bvh", read_file, files[0])->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("BM_ReadMotion/gltf", read_file, glb)->Unit(benchmark::kMillisecond);
  for (std::size_t i = 1; i < files.size(); ++i) {
    benchmark::RegisterBenchmark(("BM_ReadMotion/" + files[i].filename().string()).c_str(), read_file,
                                 files[i])
        ->Unit(benchmark::kMillisecond);
  }
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  fs::remove_all(dir);
  return 0;
}
