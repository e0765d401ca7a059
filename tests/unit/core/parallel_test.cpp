// core/parallel.h: parallel_for and parallel_invoke give the serial results and pass exceptions on.
#include "dancecut/core/parallel.h"

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstddef>
#include <mutex>
#include <set>
#include <stdexcept>
#include <thread>
#include <vector>

namespace dancecut {
namespace {

// A task whose result depends on the order of its floating-point sums (so a task split or
// reordered inside would show).
double task_value(std::size_t i) {
  double s = 0.0;
  for (std::size_t k = 1; k <= 1000 + 37 * i; ++k) s += 1.0 / static_cast<double>(k * (i + 1));
  return s;
}

TEST(parallel_for, results_identical_to_serial_for_any_thread_count) {
  constexpr std::size_t n = 101;
  std::vector<double> serial(n);
  for (std::size_t i = 0; i < n; ++i) serial[i] = task_value(i);
  for (unsigned threads : {0u, 1u, 2u, 3u, 8u}) {
    std::vector<double> out(n, -1.0);
    parallel_for(
        n, [&](std::size_t i) { out[i] = task_value(i); }, threads);
    for (std::size_t i = 0; i < n; ++i)
      EXPECT_EQ(out[i], serial[i]) << "index " << i << ", threads " << threads;
  }
}

TEST(parallel_for, runs_every_index_exactly_once) {
  constexpr std::size_t n = 1000;
  std::vector<std::atomic<int>> runs(n);
  parallel_for(
      n, [&](std::size_t i) { runs[i].fetch_add(1); }, 4);
  for (std::size_t i = 0; i < n; ++i) EXPECT_EQ(runs[i].load(), 1) << "index " << i;
}

TEST(parallel_for, uses_more_than_one_thread_when_asked) {
  // Two tasks that each wait for the other to start can only finish on two threads.
  std::atomic<int> started{0};
  std::mutex m;
  std::set<std::thread::id> ids;
  parallel_for(
      2,
      [&](std::size_t) {
        {
          const std::lock_guard<std::mutex> lock(m);
          ids.insert(std::this_thread::get_id());
        }
        started.fetch_add(1);
        while (started.load() < 2) std::this_thread::yield();
      },
      2);
  EXPECT_EQ(ids.size(), 2u);
}

TEST(parallel_for, one_thread_runs_in_order_on_the_caller) {
  std::vector<std::size_t> order;
  const auto caller = std::this_thread::get_id();
  bool same_thread = true;
  parallel_for(
      5,
      [&](std::size_t i) {
        order.push_back(i);
        same_thread = same_thread && std::this_thread::get_id() == caller;
      },
      1);
  EXPECT_EQ(order, (std::vector<std::size_t>{0, 1, 2, 3, 4}));
  EXPECT_TRUE(same_thread);
}

TEST(parallel_for, zero_tasks_calls_nothing) {
  bool called = false;
  parallel_for(0, [&](std::size_t) { called = true; });
  EXPECT_FALSE(called);
}

TEST(parallel_for, exception_reaches_the_caller) {
  for (unsigned threads : {1u, 2u, 4u}) {
    EXPECT_THROW(parallel_for(
                     50,
                     [](std::size_t i) {
                       if (i == 7) throw std::runtime_error("task 7 failed");
                     },
                     threads),
                 std::runtime_error)
        << threads << " threads";
  }
}

TEST(parallel_for, lowest_failing_index_wins) {
  // Every task throws its own index: whichever thread threw first, the caller sees index 0's.
  for (unsigned threads : {1u, 2u, 4u}) {
    try {
      parallel_for(
          16, [](std::size_t i) { throw std::out_of_range(std::to_string(i)); }, threads);
      ADD_FAILURE() << "no exception";
    } catch (const std::out_of_range& e) {
      EXPECT_STREQ(e.what(), "0") << threads << " threads";
    }
  }
}

TEST(parallel_invoke, runs_each_callable_once_and_passes_exceptions_on) {
  int a = 0, b = 0, c = 0;
  parallel_invoke([&] { a = 1; }, [&] { b = 2; }, [&] { c = 3; });
  EXPECT_EQ(a + 10 * b + 100 * c, 321);
  EXPECT_THROW(parallel_invoke([] {}, [] { throw std::logic_error("second"); }), std::logic_error);
}

TEST(thread_budget, bounds_the_threads_of_loops_in_its_scope_and_nested_loops_run_serially) {
  const unsigned outside = available_threads();
  EXPECT_EQ(outside, hardware_threads());
  {
    const thread_budget one(1);
    EXPECT_EQ(available_threads(), 1u);
    std::set<std::thread::id> ids;
    parallel_for(
        64, [&](std::size_t) { ids.insert(std::this_thread::get_id()); }, 8);
    EXPECT_EQ(ids.size(), 1u);  // no thread started: a set without a lock is safe
    EXPECT_EQ(*ids.begin(), std::this_thread::get_id());
    {
      const thread_budget three(3);
      EXPECT_EQ(available_threads(), 3u);
    }
    EXPECT_EQ(available_threads(), 1u);  // restored
  }
  EXPECT_EQ(available_threads(), outside);
  // Inside a task, a loop runs on the task's own thread.
  std::atomic<int> nested_elsewhere{0};
  parallel_for(
      4,
      [&](std::size_t) {
        EXPECT_EQ(available_threads(), 1u);
        const auto me = std::this_thread::get_id();
        parallel_for(8, [&](std::size_t) {
          if (std::this_thread::get_id() != me) nested_elsewhere.fetch_add(1);
        });
      },
      2);
  EXPECT_EQ(nested_elsewhere.load(), 0);
  EXPECT_EQ(available_threads(), outside);
  const thread_budget zero(0);  // at least one
  EXPECT_EQ(available_threads(), 1u);
}

}  // namespace
}  // namespace dancecut
