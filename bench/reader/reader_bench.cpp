// reader_bench FILE.bvh [benchmark flags]: BVH parsing in memory and forward kinematics.
//
//   BM_ParseBvh/threads:T  parse_bvh on the file's text already in memory (no I/O): MB/s
//   BM_ForwardKinematics   world positions of every point for every frame, without and with
//                          world orientations kept: frames/s and points/s
//   BM_ExtractFeatures     every per-frame signal `segment` uses (partial FK, local rotations,
//                          elbow angles, Weight Effort, toes), as `segment` runs it: frames/s
//   BM_SinCos/deg:D        one sine-cosine pair of an angle in degrees, D = 1: sincos_deg
//                          (core/trig.h, inline), D = 0: std::sin and std::cos: pairs/s
// The text is read once before timing. Throughput uses MB = 10^6 bytes.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include "dancecut/bvh/reader.h"
#include "dancecut/core/trig.h"
#include "dancecut/features/feature_set.h"
#include "dancecut/skeleton/forward_kinematics.h"

namespace {

std::string g_path;
std::string g_text;
dancecut::motion g_motion;

void BM_ParseBvh(benchmark::State& state) {
  dancecut::bvh_read_options o;
  o.threads = static_cast<unsigned>(state.range(0));
  o.parallel_min_bytes = 0;
  for (auto _ : state) {
    auto m = dancecut::parse_bvh(g_text, g_path, o);
    if (!m) state.SkipWithError(m.error().describe().c_str());
    benchmark::DoNotOptimize(m);
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * g_text.size()));
  state.counters["MB/s"] = benchmark::Counter(static_cast<double>(g_text.size()) / 1e6,
                                              benchmark::Counter::kIsIterationInvariantRate);
}

void BM_ForwardKinematics(benchmark::State& state) {
  dancecut::fk_options o;
  o.rotations = state.range(0) != 0;
  for (auto _ : state) {
    auto p = dancecut::forward_kinematics(g_motion, o);
    if (!p) state.SkipWithError(p.error().describe().c_str());
    benchmark::DoNotOptimize(p->positions.data());
  }
  const double frames = static_cast<double>(g_motion.num_frames);
  state.counters["frames/s"] = benchmark::Counter(frames, benchmark::Counter::kIsIterationInvariantRate);
  state.counters["points/s"] = benchmark::Counter(frames * static_cast<double>(g_motion.skeleton.num_points()),
                                                  benchmark::Counter::kIsIterationInvariantRate);
}

void BM_ExtractFeatures(benchmark::State& state) {
  const dancecut::body_roles roles = dancecut::find_body_roles(g_motion.skeleton);
  for (auto _ : state) {
    auto f = dancecut::extract_features(g_motion, {}, &roles);
    if (!f) {
      state.SkipWithError(f.error().describe().c_str());
      break;
    }
    benchmark::DoNotOptimize(f->weight_effort_rad_per_s.data());
  }
  state.counters["frames/s"] =
      benchmark::Counter(static_cast<double>(g_motion.num_frames), benchmark::Counter::kIsIterationInvariantRate);
}

void BM_SinCos(benchmark::State& state) {
  // The angles of the file's rotation-like values, halved as forward kinematics uses them.
  std::vector<double> angles;
  for (std::size_t i = 0; i < g_motion.values.size() && angles.size() < 65536; ++i)
    angles.push_back(0.5 * g_motion.values[i]);
  const bool deg = state.range(0) != 0;
  for (auto _ : state) {
    double acc = 0.0;
    if (deg) {
      for (double a : angles) {
        const dancecut::sin_cos sc = dancecut::sincos_deg(a);
        acc += sc.sin + sc.cos;
      }
    } else {
      for (double a : angles) {
        const double r = a * (3.14159265358979323846 / 180.0);
        acc += std::sin(r) + std::cos(r);
      }
    }
    benchmark::DoNotOptimize(acc);
  }
  state.counters["pairs/s"] =
      benchmark::Counter(static_cast<double>(angles.size()), benchmark::Counter::kIsIterationInvariantRate);
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (argc != 2) {
    std::fprintf(stderr, "usage: reader_bench FILE.bvh [--benchmark_* flags]\n");
    return 2;
  }
  g_path = argv[1];
  std::ifstream in(g_path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  g_text = std::move(s).str();
  auto m = dancecut::parse_bvh(g_text, g_path);
  if (!m) {
    std::fprintf(stderr, "%s\n", m.error().describe().c_str());
    return 2;
  }
  g_motion = std::move(*m);
  benchmark::RegisterBenchmark("BM_ParseBvh", BM_ParseBvh)->ArgName("threads")->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
  benchmark::RegisterBenchmark("BM_ForwardKinematics", BM_ForwardKinematics)->ArgName("rotations")->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();
  benchmark::RegisterBenchmark("BM_ExtractFeatures", BM_ExtractFeatures)->Unit(benchmark::kMillisecond)->UseRealTime();
  benchmark::RegisterBenchmark("BM_SinCos", BM_SinCos)->ArgName("deg")->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
