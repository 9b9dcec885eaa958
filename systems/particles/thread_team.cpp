#include "thread_team.hpp"

#include <cassert>
#include <exception>

namespace stepwise::particles {
namespace {

// Pauses before a worker sleeps, or the caller waits on the workers: some
// tens of microseconds, about the integrator's work between two evaluations
constexpr int spin_limit = 2000;

inline void pause() {
#if defined(__x86_64__) || defined(__i386__)
  __builtin_ia32_pause();
#endif
}

}  // namespace

unsigned hardware_threads() {
#ifdef __EMSCRIPTEN__
  return 1;
#else
  const unsigned cores = std::thread::hardware_concurrency();
  return cores > 0 ? cores : 1;
#endif
}

ThreadTeam::ThreadTeam(unsigned threads) {
#ifndef __EMSCRIPTEN__
  try {
    for (unsigned i = 1; i < threads; ++i) workers_.emplace_back([this, i] { work(i); });
  } catch (...) {  // a thread that could not start: stop and join the others
    stop_workers();
    throw;
  }
#else
  (void)threads;
#endif
}

ThreadTeam::~ThreadTeam() { stop_workers(); }

void ThreadTeam::stop_workers() {
  stop_.store(true, std::memory_order_relaxed);
  generation_.fetch_add(1, std::memory_order_release);
  generation_.notify_all();
  for (std::thread& worker : workers_) worker.join();
  workers_.clear();
}

void ThreadTeam::dispatch(std::size_t n, const void* task, Trampoline call) {
  // One loop at a time: a run() from inside a task would overwrite the
  // loop the workers are reading
  assert(pending_.load(std::memory_order_acquire) == 0);
  task_ = task;
  call_ = call;
  n_ = n;
  pending_.store(static_cast<unsigned>(workers_.size()), std::memory_order_relaxed);
  generation_.fetch_add(1, std::memory_order_release);  // publishes task_, call_, n_
  generation_.notify_all();
  // The caller's chunk; should it throw, the workers still finish theirs
  // (they use *task, on the caller's stack) before the exception leaves
  std::exception_ptr thrown;
  try {
    call(task, 0, chunk_begin(n, size(), 1));
  } catch (...) {
    thrown = std::current_exception();
  }
  for (int spin = 0; pending_.load(std::memory_order_acquire) != 0; ++spin) {
    if (spin < spin_limit) {
      pause();
    } else {
      const unsigned left = pending_.load(std::memory_order_acquire);
      if (left != 0) pending_.wait(left, std::memory_order_acquire);
    }
  }
  if (thrown) std::rethrow_exception(thrown);
}

void ThreadTeam::work(unsigned index) {
  std::uint64_t seen = 0;
  for (;;) {
    for (int spin = 0; generation_.load(std::memory_order_acquire) == seen; ++spin) {
      if (spin < spin_limit)
        pause();
      else
        generation_.wait(seen, std::memory_order_acquire);
    }
    seen = generation_.load(std::memory_order_acquire);
    if (stop_.load(std::memory_order_relaxed)) return;
    call_(task_, chunk_begin(n_, size(), index), chunk_begin(n_, size(), index + 1));
    if (pending_.fetch_sub(1, std::memory_order_acq_rel) == 1) pending_.notify_one();
  }
}

}  // namespace stepwise::particles
