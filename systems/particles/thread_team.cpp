#include "thread_team.hpp"

#include <algorithm>
#include <cassert>
#include <exception>

namespace stepwise::particles {
namespace {

// Pauses before a worker sleeps, or the caller waits on the workers: some
// tens of microseconds, about the integrator's work between two evaluations
constexpr int spin_limit = 2000;

// Blocks per share in a loop of 16 items a share or more: enough that a
// thread 40% slower hands most of its excess to the other (the last block's
// imbalance is 1/16 of a share), few enough that claiming them (an
// uncontended atomic add each) costs nothing.  A shorter loop claims item
// by item.
constexpr std::size_t blocks_per_share = 16;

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

ThreadTeam::ThreadTeam(unsigned threads) : shares_(std::make_unique<Share[]>(threads)) {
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
  const unsigned threads = size();
  block_ = std::max<std::size_t>(1, n / (std::size_t{threads} * blocks_per_share));
  for (unsigned i = 0; i < threads; ++i) {
    shares_[i].next.store(share_begin(n, threads, i), std::memory_order_relaxed);
    shares_[i].end = share_begin(n, threads, i + 1);
  }
  pending_.store(static_cast<unsigned>(workers_.size()), std::memory_order_relaxed);
  generation_.fetch_add(1, std::memory_order_release);  // publishes the loop above
  generation_.notify_all();
  // Should a block of the caller throw, the other blocks still run (they use
  // *task, on the caller's stack) before the exception leaves
  const std::exception_ptr thrown = run_blocks(0);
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

std::exception_ptr ThreadTeam::run_blocks(unsigned index) {
  std::exception_ptr thrown;
  const unsigned threads = size();
  // Its own share first, then the others' in turn
  for (unsigned k = 0; k < threads; ++k) {
    Share& share = shares_[(index + k) % threads];
    for (;;) {
      const std::size_t begin = share.next.fetch_add(block_, std::memory_order_relaxed);
      if (begin >= share.end) break;
      const std::size_t end = std::min(begin + block_, share.end);
      if (index != 0) {  // a worker: an exception ends the program
        call_(task_, begin, end);
        continue;
      }
      try {
        call_(task_, begin, end);
      } catch (...) {
        if (!thrown) thrown = std::current_exception();
      }
    }
  }
  return thrown;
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
    run_blocks(index);
    if (pending_.fetch_sub(1, std::memory_order_acq_rel) == 1) pending_.notify_one();
  }
}

}  // namespace stepwise::particles
