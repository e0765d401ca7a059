// Independent work on the machine's cores: a loop whose iterations write their own outputs, run on
// a few threads (the caller's one of them), so the results are the same as a serial run.
#pragma once

#include <cstddef>
#include <functional>
#include <utility>

namespace dancecut {

// Runs task(i) once for every i in [0, count) on up to `max_threads` threads (0: one per
// hardware thread; the calling thread is one of them), never more than available_threads(), and
// returns when every call has returned. Each task runs with a budget of one thread, so a
// parallel_for inside a task runs serially.
// Indices are handed out in increasing order to whichever thread is free, so put the longest
// tasks first. Tasks must not share outputs: each writes its own, and then the results are those of
// `for (i = 0; i < count; ++i) task(i)` whatever the number of threads.
// Exceptions: the first task to throw stops the hand-out of indices not yet started; the others
// running finish, and the exception of the lowest index that threw is rethrown to the caller.
// A count of 0 or 1, or one thread, runs on the calling thread without starting any.
void parallel_for(std::size_t count, const std::function<void(std::size_t)>& task, unsigned max_threads = 0);

// Runs the callables concurrently (parallel_for over them, in the order given) and returns when
// all have returned; exceptions as parallel_for's.
template <class... F>
void parallel_invoke(F&&... tasks) {
  const std::function<void()> all[] = {std::function<void()>(std::forward<F>(tasks))...};
  parallel_for(sizeof...(F), [&](std::size_t i) { all[i](); });
}

// std::thread::hardware_concurrency(), at least 1.
unsigned hardware_threads();

// The threads a parallel_for started on this thread may use: hardware_threads(), or the budget of
// the innermost thread_budget in scope on this thread.
unsigned available_threads();

// Within its scope, parallel_for on this thread uses at most `threads` (at least 1) threads: a
// batch that runs its own jobs side by side (`dancecut index --jobs N`) gives each job its share,
// so N jobs run on N threads.
class thread_budget {
 public:
  explicit thread_budget(unsigned threads);
  ~thread_budget();
  thread_budget(const thread_budget&) = delete;
  thread_budget& operator=(const thread_budget&) = delete;

 private:
  unsigned previous_;
};

}  // namespace dancecut
