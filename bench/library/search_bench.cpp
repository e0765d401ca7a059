// search_bench [N] [QUERIES]: N units (default 1,000,000) in a unit_index, their keys made from
// the descriptors of real synthetic units (24 dances) plus noise, all of one length (4 counts: the
// worst case, every unit passes the length filter); QUERIES searches (default 21), each the best 10
// after re-ranking 256 candidates on whole trajectories. Prints the median and maximum query time,
// with and without --mirror, the index's bytes per unit and the process's resident memory growth.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <string>
#include <vector>

#include "dancecut/features/feature_set.h"
#include "dancecut/library/descriptor.h"
#include "dancecut/library/search.h"
#include "dancecut/segment/segmentation.h"
#include "dancecut/synth/dancer.h"

using namespace dancecut;

namespace {

double thread_cpu_ms() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) * 1e3 + static_cast<double>(t.tv_nsec) / 1e6;
}

double rss_mb() {
  std::ifstream in("/proc/self/statm");
  long pages = 0, rss = 0;
  in >> pages >> rss;
  return static_cast<double>(rss) * 4096.0 / 1e6;
}

std::vector<unit_descriptor> real_units() {
  std::vector<unit_descriptor> out;
  for (std::uint64_t seed = 1; seed <= 24; ++seed) {
    synth_options so;
    so.bpm = 100.0 + 2.0 * static_cast<double>(seed);
    so.choreography.num_phrases = 4;
    so.choreography.seed = seed;
    result<synth_dance> d = synthesize_dance(so);
    if (!d) continue;
    const body_roles roles = find_body_roles(d->dance.skeleton);
    result<feature_set> f = extract_features(d->dance, {}, &roles);
    result<count_grid> g =
        count_grid::from_tempo(so.bpm, so.start_s, d->dance.frame_time_s, d->dance.num_frames);
    if (!f || !g) continue;
    // Every 4-count window starting on a count: many distinct 4-count units.
    for (std::size_t a = 0; a + 4 < g->size(); ++a) {
      result<unit_descriptor> u = describe_span(d->dance, roles, *f, *g, a, a + 4);
      if (u) out.push_back(std::move(*u));
    }
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  const std::size_t n = argc > 1 ? std::strtoull(argv[1], nullptr, 10) : 1000000;
  const int queries = argc > 2 ? std::atoi(argv[2]) : 21;
  const std::vector<unit_descriptor> pool = real_units();
  if (pool.empty()) return 1;
  std::vector<std::vector<float>> keys;
  for (const unit_descriptor& u : pool) keys.push_back(search_key(u.pose, u.counts));
  synth_rng rng(42);
  const double rss0 = rss_mb();
  unit_index index;
  index.reserve(n);
  std::vector<float> key(k_key_floats);
  for (std::size_t i = 0; i < n; ++i) {
    const std::vector<float>& base = keys[i % keys.size()];
    for (std::size_t k = 0; k < k_key_floats; ++k)
      key[k] = base[k] + 0.05f * static_cast<float>(rng.normal());
    index.add(static_cast<std::int64_t>(i + 1), static_cast<std::int64_t>(i / 200 + 1), 4,
              static_cast<float>(rng.uniform()), static_cast<float>(2.0 * rng.uniform()),
              static_cast<float>(rng.uniform()), key);
  }
  const double rss1 = rss_mb();
  const pose_source poses = [&](std::int64_t id) {
    const unit_descriptor& u = pool[static_cast<std::size_t>(id - 1) % pool.size()];
    return refine_data{u.pose, u.left_feet, u.right_feet};
  };
  for (int mirror = 0; mirror < 2; ++mirror) {
    std::vector<double> ms, cpu;
    for (int q = 0; q < queries; ++q) {
      search_filters f;
      f.limit = 10;
      f.mirror = mirror != 0;
      const double c0 = thread_cpu_ms();
      const auto t0 = std::chrono::steady_clock::now();
      const std::vector<search_hit> hits =
          index.search(pool[static_cast<std::size_t>(q * 37) % pool.size()], f, poses);
      const auto t1 = std::chrono::steady_clock::now();
      if (hits.size() != 10) return 1;
      ms.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
      cpu.push_back(thread_cpu_ms() - c0);
    }
    std::sort(ms.begin(), ms.end());
    std::sort(cpu.begin(), cpu.end());
    // Wall time counts the time other processes hold the core; the thread's CPU time does not.
    std::printf(
        "units %zu  mirror %s  wall median %.1f ms (max %.1f), CPU median %.1f ms (max %.1f), %d queries\n",
        n, mirror ? "on " : "off", ms[ms.size() / 2], ms.back(), cpu[cpu.size() / 2], cpu.back(), queries);
  }
  std::printf("index %.1f MB (%.0f bytes per unit), resident memory growth %.1f MB\n",
              static_cast<double>(index.memory_bytes()) / 1e6,
              static_cast<double>(index.memory_bytes()) / static_cast<double>(n), rss1 - rss0);
  return 0;
}
