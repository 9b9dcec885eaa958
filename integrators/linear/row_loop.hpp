#pragma once
// Where a loop over independent rows runs, for the products by rows of
// sparse_rows.hpp.  The implicit methods pass one that runs on the system's
// threads (OdeSystem::for_each_range, shifted_linear_solver.cpp).

#include <cstddef>

namespace stepwise {

// Where a loop over independent rows runs: body(begin, end) on pieces that
// cover [0, n) once, perhaps on several threads at once.  body must not
// throw.  This one runs the whole loop on the caller.
class RowLoop {
 public:
  virtual ~RowLoop() = default;
  template <class Body>
  void operator()(std::size_t n, const Body& body) const {
    run(n, &body, [](const void* b, std::size_t begin, std::size_t end) {
      (*static_cast<const Body*>(b))(begin, end);
    });
  }
  using Task = void (*)(const void* body, std::size_t begin, std::size_t end);
  virtual void run(std::size_t n, const void* body, Task task) const { task(body, 0, n); }
};

// The loop on the caller alone
const RowLoop& one_thread();

}  // namespace stepwise
