// format_read_bench FILE.bvh [benchmark flags]: the time to read one take in each motion format.
//
//   BM_ReadMotion/bvh      read_motion on the BVH (the file from disk, page cache warm)
//   BM_ReadMotion/gltf     the same take written as glTF 2.0 binary by write_motion_assimp, read back
//   BM_ReadMotion/fbx      ... as binary FBX
//   BM_ReadMotion/collada  ... as Collada
// Every read includes the file's I/O and, for the assimp formats, assimp's import and our sampling
// onto the flat skeleton (io/motion_file.h). Counters: frames/s and file MB.
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <string>

#include "dancecut/io/motion_export.h"
#include "dancecut/io/motion_file.h"

namespace {

namespace fs = std::filesystem;
fs::path g_dir;
fs::path g_files[4];  // bvh, gltf, fbx, collada
std::size_t g_frames = 0;

void BM_ReadMotion(benchmark::State& state) {
  const fs::path& p = g_files[state.range(0)];
  for (auto _ : state) {
    auto m = dancecut::read_motion(p);
    if (!m) {
      state.SkipWithError(m.error().describe().c_str());
      break;
    }
    benchmark::DoNotOptimize(m->channels.data());
  }
  state.counters["frames/s"] =
      benchmark::Counter(static_cast<double>(g_frames), benchmark::Counter::kIsIterationInvariantRate);
  state.counters["MB"] = static_cast<double>(fs::file_size(p)) / 1e6;
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (argc < 2) {
    std::fprintf(stderr, "usage: format_read_bench FILE.bvh [benchmark flags]\n");
    return 2;
  }
  auto m = dancecut::read_motion(argv[1]);
  if (!m) {
    std::fprintf(stderr, "%s\n", m.error().describe().c_str());
    return 2;
  }
  g_frames = m->num_frames;
  g_dir = fs::temp_directory_path() / ("dancecut_format_bench_" + std::to_string(::getpid()));
  fs::create_directories(g_dir);
  g_files[0] = argv[1];
  const dancecut::motion_format formats[] = {dancecut::motion_format::gltf, dancecut::motion_format::fbx,
                                             dancecut::motion_format::collada};
  const char* ext[] = {".glb", ".fbx", ".dae"};
  for (int i = 0; i < 3; ++i) {
    g_files[i + 1] = g_dir / (std::string("take") + ext[i]);
    if (auto s = dancecut::write_motion_assimp(g_files[i + 1], *m, {0, m->num_frames}, formats[i]); !s) {
      std::fprintf(stderr, "%s\n", s.error().describe().c_str());
      return 1;
    }
  }
  const char* names[] = {"bvh", "gltf", "fbx", "collada"};
  for (int i = 0; i < 4; ++i) {
    benchmark::RegisterBenchmark((std::string("BM_ReadMotion/") + names[i]).c_str(), BM_ReadMotion)
        ->Arg(i)
        ->Unit(benchmark::kMillisecond);
  }
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  fs::remove_all(g_dir);
  return 0;
}
