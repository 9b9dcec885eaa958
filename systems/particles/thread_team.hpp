#pragma once
// A fixed team of threads for the particle system's per-spring and
// per-particle loops: run(n, task) calls task(begin, end) on contiguous
// blocks that cover [0, n) once, and returns when every block is done.
// Thread i starts on its share [n i / size(), n (i + 1) / size()), block by
// block from the front (share 0 on the calling thread); a thread whose share
// is done takes the next blocks of the others' shares.  So a core that runs
// slower (a busy sibling of a virtual CPU, a frequency step) leaves the rest
// of its share to the faster one instead of holding up the loop, while each
// thread mostly touches the entries it touched in the loop before.  Which
// thread runs a block changes nothing a block computes.  The workers spin
// briefly for the next loop (a derivative evaluation follows the
// integrator's few vector operations), then sleep on an atomic wait, so an
// idle team costs no core.  A task must not throw on a worker (that ends the
// program); on the caller the first exception leaves run() once every block
// has run.  With one thread (or without thread support, as under Emscripten)
// run() is a plain call of task(0, n).

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <exception>
#include <memory>
#include <thread>
#include <vector>

namespace stepwise::particles {

class ThreadTeam {
 public:
  // threads >= 1; threads - 1 workers are started
  explicit ThreadTeam(unsigned threads);
  ~ThreadTeam();
  ThreadTeam(const ThreadTeam&) = delete;
  ThreadTeam& operator=(const ThreadTeam&) = delete;

  unsigned size() const { return static_cast<unsigned>(workers_.size()) + 1; }

  template <class Task>
  void run(std::size_t n, const Task& task) {
    if (workers_.empty() || n < size()) {
      task(std::size_t{0}, n);
      return;
    }
    dispatch(n, &task, [](const void* t, std::size_t begin, std::size_t end) {
      (*static_cast<const Task*>(t))(begin, end);
    });
  }

  // Share i of [0, n) split into `parts`: [n i / parts, n (i + 1) / parts)
  static std::size_t share_begin(std::size_t n, unsigned parts, unsigned i) {
    return n * i / parts;
  }

 private:
  using Trampoline = void (*)(const void*, std::size_t, std::size_t);
  // One thread's share of the current loop: its next unclaimed item and its
  // end, on a cache line of its own (its owner claims blocks from it)
  struct alignas(64) Share {
    std::atomic<std::size_t> next{0};
    std::size_t end = 0;
  };
  void dispatch(std::size_t n, const void* task, Trampoline call);
  // Runs the blocks of share `index`, then those left in the other shares;
  // returns the first exception a block threw (the caller's), or null
  std::exception_ptr run_blocks(unsigned index);
  void work(unsigned index);
  void stop_workers();

  // The loop (written by the caller, then published by generation_), the
  // counter the workers spin on, and the one the caller waits on, each on a
  // cache line of its own: a write to one does not take the line another
  // thread is reading
  std::vector<std::thread> workers_;
  const void* task_ = nullptr;
  Trampoline call_ = nullptr;
  std::size_t block_ = 1;                                 // items per claimed block
  std::unique_ptr<Share[]> shares_;                       // size() of them
  std::atomic<bool> stop_{false};                         // set before the last generation step
  alignas(64) std::atomic<std::uint64_t> generation_{0};  // one more per loop; workers wait on it
  alignas(64) std::atomic<unsigned> pending_{0};          // workers still in the current loop
};  // (alignas makes the size a multiple of 64: pending_'s line holds nothing else)

// The number of threads a system uses when told 0: the machine's cores.
unsigned hardware_threads();

}  // namespace stepwise::particles
