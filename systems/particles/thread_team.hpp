#pragma once
// A fixed team of threads for the particle system's per-spring and
// per-particle loops: run(n, task) calls task(begin, end) on size()
// contiguous chunks of [0, n), chunk 0 on the calling thread, and returns when
// every chunk is done.  The workers spin briefly for the next loop (a
// derivative evaluation follows the integrator's few vector operations), then
// sleep on an atomic wait, so an idle team costs no core.  A task must not
// throw on a worker (that ends the program); on the caller its exception
// leaves run() once the workers are done.  With one thread (or without thread support, as under
// Emscripten) run() is a plain call of task(0, n).

#include <atomic>
#include <cstddef>
#include <cstdint>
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

  // Chunk i of [0, n) split into `parts`: [n i / parts, n (i + 1) / parts)
  static std::size_t chunk_begin(std::size_t n, unsigned parts, unsigned i) {
    return n * i / parts;
  }

 private:
  using Trampoline = void (*)(const void*, std::size_t, std::size_t);
  void dispatch(std::size_t n, const void* task, Trampoline call);
  void work(unsigned index);
  void stop_workers();

  std::vector<std::thread> workers_;
  std::atomic<std::uint64_t> generation_{0};  // one more per loop; workers wait on it
  std::atomic<unsigned> pending_{0};          // workers still in the current loop
  std::atomic<bool> stop_{false};             // set before the last generation step
  const void* task_ = nullptr;
  Trampoline call_ = nullptr;
  std::size_t n_ = 0;
};

// The number of threads a system uses when told 0: the machine's cores.
unsigned hardware_threads();

}  // namespace stepwise::particles
