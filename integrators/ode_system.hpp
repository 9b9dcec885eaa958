#pragma once
// The one interface between systems/ and integrators/: a first-order system
//   y' = f(t, y),  y in R^n,
// evaluated on contiguous doubles.  The public calls count every evaluation,
// so every method's cost is measured the same way, by the system itself.

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

namespace stepwise {

// Compressed sparse row matrix: row r holds the entries
// value[row_start[r] .. row_start[r+1]) at columns column[...] (sorted within a row).
struct SparseMatrixCsr {
  std::size_t rows = 0;
  std::size_t cols = 0;
  std::vector<std::size_t> row_start;  // rows + 1 entries
  std::vector<std::size_t> column;     // one per nonzero
  std::vector<double> value;           // one per nonzero

  std::size_t nonzeros() const { return value.size(); }
};

// How many times the system was asked for what.
struct EvaluationCounts {
  std::uint64_t derivative = 0;
  std::uint64_t jacobian = 0;  // dense or sparse
};

// A method asked the system for something it does not provide.
class MissingCapability : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

// A run stopped from outside: by another thread, or a signal handler (the
// Python module's Ctrl-C), through request_cancel().  Every evaluation
// checks the flag (one relaxed load), so every method, ours and the
// libraries', stops at its next evaluation and the exception leaves integrate().
class Cancelled : public std::runtime_error {
 public:
  Cancelled() : std::runtime_error("the run was cancelled") {}
};
inline std::atomic<bool> cancel_requested{false};
inline void request_cancel() { cancel_requested.store(true, std::memory_order_relaxed); }
inline void clear_cancel() { cancel_requested.store(false, std::memory_order_relaxed); }

class OdeSystem {
 public:
  virtual ~OdeSystem() = default;

  // A short name for messages and tables ("dahlquist", "scene cloth.toml").
  virtual std::string name() const = 0;
  virtual std::size_t dimension() const = 0;

  // f(t, y) into dydt; both spans have dimension() entries.
  void derivative(double t, std::span<const double> y, std::span<double> dydt) const {
    if (cancel_requested.load(std::memory_order_relaxed)) throw Cancelled();
    ++counts_.derivative;
    evaluate_derivative(t, y, dydt);
  }

  // Analytic Jacobian J = df/dy, if the system has one.  A system that gives
  // only the sparse form gets the dense one from it.
  virtual bool has_sparse_jacobian() const { return false; }
  virtual bool has_jacobian() const { return has_sparse_jacobian(); }

  // Dense J, row-major: J[i * n + j] = df_i / dy_j, n * n entries.
  void jacobian(double t, std::span<const double> y, std::span<double> J) const {
    if (!has_jacobian()) throw MissingCapability(name() + " has no analytic Jacobian");
    if (cancel_requested.load(std::memory_order_relaxed)) throw Cancelled();
    ++counts_.jacobian;
    evaluate_jacobian(t, y, J);
  }

  // Sparse J; the pattern may change between calls (collisions come and go).
  void sparse_jacobian(double t, std::span<const double> y, SparseMatrixCsr& J) const {
    if (!has_sparse_jacobian()) throw MissingCapability(name() + " has no sparse Jacobian");
    if (cancel_requested.load(std::memory_order_relaxed)) throw Cancelled();
    ++counts_.jacobian;
    evaluate_sparse_jacobian(t, y, J);
  }

  // A definite form W of the sparse Jacobian, for the implicit methods'
  // setting jacobian = definite: W has J's pattern, and on a second-order
  // system with masses M its velocity system S = I - c Wv - c^2 Wx has
  // M S symmetric positive definite for every c > 0 (S's eigenvalues real
  // and >= 1), where J's may not (a particle system drops the terms of
  // compressed springs and of the dampers' positions, Choi & Ko 2002).
  // The linearized method becomes a W-method, still of order 1.  Newton's
  // iterations keep the exact residual, so where they converge it is to
  // the same steps, but with W they contract more slowly, if at all.
  virtual bool has_definite_jacobian() const { return false; }
  void definite_sparse_jacobian(double t, std::span<const double> y, SparseMatrixCsr& W) const {
    if (!has_definite_jacobian())
      throw MissingCapability(name() + " has no definite form of its Jacobian");
    if (cancel_requested.load(std::memory_order_relaxed)) throw Cancelled();
    ++counts_.jacobian;
    evaluate_definite_sparse_jacobian(t, y, W);
  }

  // Second-order structure: y = [x; v] with x' = v, each half of this size.
  // Zero when the system is not of that form.  Symplectic Euler and velocity
  // Verlet need it (see second_order_view.hpp).
  virtual std::size_t second_order_size() const { return 0; }
  // The entries of x come in blocks of this many consecutive ones that
  // belong together (the D components of one particle); the multigrid
  // preconditioner of the implicit methods aggregates them as one.
  virtual std::size_t position_block_size() const { return 1; }

  // An element-wise loop over the state, body(begin, end) on pieces that
  // cover [0, dimension()) once, run where the system's derivative runs each
  // piece: a system that evaluates on several threads runs each piece on the
  // thread that computes those entries' slopes (mostly: a thread done early
  // may take another's), so a method's stage sums stay in that thread's
  // cache.  body must treat each entry alone (a sum
  // over the state is not element-wise); then any split gives the same bits.
  // body must not throw, nor call back into the system.  The default is one
  // piece on the caller.
  template <class Body>
  void for_each_part(const Body& body) const {
    run_parts(&body, [](const void* b, std::size_t begin, std::size_t end) {
      (*static_cast<const Body*>(b))(begin, end);
    });
  }

  // A loop over n independent items (the rows of the implicit methods'
  // sparse products), body(begin, end) on pieces that cover [0, n) once, on
  // the threads the system evaluates on.  body must not throw, nor call back
  // into the system.  The default is one piece on the caller.
  template <class Body>
  void for_each_range(std::size_t n, const Body& body) const {
    run_ranges(n, &body, [](const void* b, std::size_t begin, std::size_t end) {
      (*static_cast<const Body*>(b))(begin, end);
    });
  }

  const EvaluationCounts& counts() const { return counts_; }
  void reset_counts() const { counts_ = {}; }

 protected:
  using PartTask = void (*)(const void* body, std::size_t begin, std::size_t end);
  // for_each_part's loop: task(body, begin, end) over the pieces
  virtual void run_parts(const void* body, PartTask task) const { task(body, 0, dimension()); }
  // for_each_range's loop: task(body, begin, end) over pieces of [0, n)
  virtual void run_ranges(std::size_t n, const void* body, PartTask task) const {
    task(body, 0, n);
  }
  virtual void evaluate_derivative(double t, std::span<const double> y,
                                   std::span<double> dydt) const = 0;
  // Default: scatter the sparse Jacobian into the dense one.
  virtual void evaluate_jacobian(double t, std::span<const double> y, std::span<double> J) const {
    evaluate_sparse_jacobian(t, y, sparse_scratch_);
    std::fill(J.begin(), J.end(), 0.0);
    const std::size_t n = dimension();
    for (std::size_t r = 0; r < sparse_scratch_.rows; ++r)
      for (std::size_t k = sparse_scratch_.row_start[r]; k < sparse_scratch_.row_start[r + 1]; ++k)
        J[r * n + sparse_scratch_.column[k]] += sparse_scratch_.value[k];
  }
  virtual void evaluate_sparse_jacobian(double /*t*/, std::span<const double> /*y*/,
                                        SparseMatrixCsr& /*J*/) const {}
  virtual void evaluate_definite_sparse_jacobian(double /*t*/, std::span<const double> /*y*/,
                                                 SparseMatrixCsr& /*W*/) const {}

 private:
  mutable EvaluationCounts counts_;
  mutable SparseMatrixCsr sparse_scratch_;
};

}  // namespace stepwise
