#pragma once
// A sparse matrix by rows, and the three products the Krylov solvers and the
// multigrid take with it: y = A x, y += A x and r = b - A x.  Large ones
// (20000 nonzeros and more: Eigen's threshold for its own parallel product,
// Eigen/src/SparseCore/SparseDenseProduct.h) split their rows over the
// threads of a RowLoop.  Each row's sum runs over its columns left to right
// from its start value (0, y_i or b_i), the order in which Eigen's product
// of a column-major matrix adds to that row: so one thread and any split
// give the bits of Eigen's A * x.

#include <Eigen/Core>
#include <Eigen/SparseCore>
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

class SparseRows {
 public:
  // Products at or above this many nonzeros run on the loop's threads
  static constexpr Eigen::Index parallel_nonzeros = 20000;

  SparseRows() = default;
  // A copied by rows; its products run on loop (which must outlive them)
  explicit SparseRows(const Eigen::SparseMatrix<double>& A, const RowLoop& loop = one_thread()) {
    assign(A, loop);
  }
  void assign(const Eigen::SparseMatrix<double>& A, const RowLoop& loop = one_thread());

  Eigen::Index rows() const { return A_.rows(); }
  Eigen::Index cols() const { return A_.cols(); }
  Eigen::Index nonzeros() const { return A_.nonZeros(); }
  const Eigen::SparseMatrix<double, Eigen::RowMajor>& matrix() const { return A_; }
  const RowLoop& loop() const { return *loop_; }

  // y = A x
  void multiply(const Eigen::VectorXd& x, Eigen::VectorXd& y) const;
  // y += A x
  void add_product(const Eigen::VectorXd& x, Eigen::VectorXd& y) const;
  // r = b - A x
  void residual(const Eigen::VectorXd& b, const Eigen::VectorXd& x, Eigen::VectorXd& r) const;

 private:
  template <class Row>
  void over_rows(const Row& row) const;

  Eigen::SparseMatrix<double, Eigen::RowMajor> A_;
  const RowLoop* loop_ = &one_thread();
};

}  // namespace stepwise
