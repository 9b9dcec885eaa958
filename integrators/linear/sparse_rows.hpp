#pragma once
// A sparse matrix by rows, and the three products the Krylov solvers and the
// multigrid take with it: y = A x, y += A x and r = b - A x.  Large ones
// (20000 nonzeros and more, about Eigen's threshold for its own parallel
// product of a row-major matrix, Eigen/src/SparseCore/SparseDenseProduct.h)
// split their rows over the threads of a RowLoop (row_loop.hpp).  Each
// row's sum runs over its columns left to right from its start value (0,
// y_i or b_i), the order in which Eigen's product of a column-major matrix
// adds to that row: so one thread and any split give the bits of Eigen's
// A * x (compiled without fused multiply-adds, integrators/CMakeLists.txt).

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <cstddef>
#include <vector>

#include "row_loop.hpp"

namespace stepwise {

class SparseRows {
 public:
  // Products at or above this many nonzeros run on the loop's threads
  static constexpr Eigen::Index parallel_nonzeros = 20000;

  SparseRows() = default;
  // A copied by rows; its products run on loop (which must outlive them)
  explicit SparseRows(const Eigen::SparseMatrix<double>& A, const RowLoop& loop = one_thread()) {
    assign(A, loop);
  }
  SparseRows(const Eigen::SparseMatrix<double>&, RowLoop&&) = delete;  // the loop is referenced
  // The same, into this one's arrays: a matrix of no more nonzeros than an
  // earlier one allocates nothing (the implicit methods assign each new
  // Jacobian's matrix)
  void assign(const Eigen::SparseMatrix<double>& A, const RowLoop& loop = one_thread());
  void assign(const Eigen::SparseMatrix<double>&, RowLoop&&) = delete;

  Eigen::Index rows() const { return rows_; }
  Eigen::Index cols() const { return cols_; }
  Eigen::Index nonzeros() const { return static_cast<Eigen::Index>(value_.size()); }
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

  // Compressed rows: row i's entries are [start_[i], start_[i + 1]) of
  // column_ and value_, by increasing column
  Eigen::Index rows_ = 0, cols_ = 0;
  std::vector<int> start_, column_, next_;  // next_: assign's work, one per row
  std::vector<double> value_;
  const RowLoop* loop_ = &one_thread();
};

}  // namespace stepwise
