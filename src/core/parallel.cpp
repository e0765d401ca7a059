// Independent work on the machine's cores (include/dancecut/core/parallel.h).
#include "dancecut/core/parallel.h"

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace dancecut {

unsigned hardware_threads() { return std::max(1u, std::thread::hardware_concurrency()); }

namespace {
thread_local unsigned t_budget = 0;  // 0: no thread_budget in scope on this thread
}  // namespace

unsigned available_threads() { return t_budget == 0 ? hardware_threads() : t_budget; }

thread_budget::thread_budget(unsigned threads) : previous_(t_budget) { t_budget = std::max(1u, threads); }
thread_budget::~thread_budget() { t_budget = previous_; }

void parallel_for(std::size_t count, const std::function<void(std::size_t)>& task, unsigned max_threads) {
  const std::size_t threads = std::min<std::size_t>(
      count, std::min(available_threads(), max_threads == 0 ? hardware_threads() : max_threads));
  if (threads <= 1) {
    for (std::size_t i = 0; i < count; ++i) task(i);
    return;
  }
  std::atomic<std::size_t> next{0};
  std::atomic<bool> failed{false};
  std::mutex m;
  std::exception_ptr first_error;
  std::size_t first_index = count;
  const auto work = [&] {
    const thread_budget one(1);  // a task runs on one thread: nested loops do not multiply them
    for (;;) {
      if (failed.load(std::memory_order_relaxed)) return;
      const std::size_t i = next.fetch_add(1, std::memory_order_relaxed);
      if (i >= count) return;
      try {
        task(i);
      } catch (...) {
        const std::lock_guard<std::mutex> lock(m);
        if (i < first_index) {
          first_index = i;
          first_error = std::current_exception();
        }
        failed.store(true, std::memory_order_relaxed);
      }
    }
  };
  std::vector<std::thread> pool;
  pool.reserve(threads - 1);
  try {
    for (std::size_t t = 1; t < threads; ++t) pool.emplace_back(work);
  } catch (...) {
    // No thread to be had (std::system_error): the calling thread does the rest alone.
  }
  work();
  for (std::thread& t : pool) t.join();
  if (first_error) std::rethrow_exception(first_error);
}

}  // namespace dancecut
