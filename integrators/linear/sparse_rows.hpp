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
//
// A matrix whose entries fill most of aligned B x B blocks (B = 2 or 3: the
// velocity system of a 2D or 3D particle scene; at most one missing entry
// for every two stored) is stored by blocks (block_rows.hpp): one column
// index per block, the block's values by columns, its missing entries as
// zeros.  The multigrid builds its levels by blocks and hands them over as
// they are.  A block row sums its B rows side by side, each
// still over its columns left to right, reading one index per B^2 values
// where rows read one per value: on the 128 x 128 cloth's velocity system
// 8.4 bytes a nonzero instead of 12, and a product twice as fast (0.15 ns a
// nonzero against 0.31, repeated on one matrix; the linearized backward
// Euler step 1.6 times as fast, stiff_scale_benchmark).  A
// stored zero adds a term 0 x_j = +-0, which changes no sum: the bits are
// those of Eigen's product but for the sign of a zero sum from a start of
// -0, and where x_j is not finite.

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <cstddef>
#include <vector>

#include "block_rows.hpp"
#include "row_loop.hpp"

namespace stepwise {

class SparseRows {
 public:
  // Products at or above this many nonzeros run on the loop's threads
  static constexpr Eigen::Index parallel_nonzeros = 20000;

  SparseRows() = default;
  // A copied by rows, or by block x block blocks where they hold its entries
  // (block 2 or 3, above); its products run on loop (which must outlive them)
  explicit SparseRows(const Eigen::SparseMatrix<double>& A, const RowLoop& loop = one_thread(),
                      Eigen::Index block = 1) {
    assign(A, loop, block);
  }
  SparseRows(const Eigen::SparseMatrix<double>&, RowLoop&&, Eigen::Index = 1) = delete;
  // The same, into this one's arrays: a matrix of no more stored blocks
  // than an earlier one allocates nothing (the implicit methods assign each
  // new Jacobian's matrix)
  void assign(const Eigen::SparseMatrix<double>& A, const RowLoop& loop = one_thread(),
              Eigen::Index block = 1);
  void assign(const Eigen::SparseMatrix<double>&, RowLoop&&, Eigen::Index = 1) = delete;
  // A's values alone, A with the pattern of the matrix the last assign(A,
  // ...) took (the implicit methods' matrices while the Jacobian's pattern
  // stays): one pass over A's values into their places.  False, and
  // nothing changed, where it cannot place them (A or the last matrix not
  // compressed, another count of entries, the last assign by blocks).
  bool assign_values(const Eigen::SparseMatrix<double>& A);
  // A's arrays taken as they are (A.block 1, 2 or 3), by swapping: A gets
  // this one's old arrays back, to be reused
  void assign(BlockRows& A, const RowLoop& loop = one_thread());
  void assign(BlockRows&, RowLoop&&) = delete;

  Eigen::Index rows() const { return m_.rows(); }
  Eigen::Index cols() const { return m_.cols(); }
  Eigen::Index nonzeros() const { return static_cast<Eigen::Index>(m_.value.size()); }
  // 1 when stored by rows, else the size of the blocks it is stored by
  Eigen::Index block() const { return m_.block; }
  // The matrix as stored
  const BlockRows& blocks() const { return m_; }
  const RowLoop& loop() const { return *loop_; }

  // y = A x
  void multiply(const Eigen::VectorXd& x, Eigen::VectorXd& y) const;
  // y += A x
  void add_product(const Eigen::VectorXd& x, Eigen::VectorXd& y) const;
  // r = b - A x
  void residual(const Eigen::VectorXd& b, const Eigen::VectorXd& x, Eigen::VectorXd& r) const;

 private:
  template <bool Subtract, class First>
  void over_rows(const Eigen::VectorXd& x, const First& first, Eigen::VectorXd& out) const;

  BlockRows m_;  // by rows: blocks of 1 x 1
  BlockRowsWork work_;
  // Where each stored value of the last matrix assigned from Eigen's went
  // in m_.value (empty: that matrix was not compressed, or m_ came as blocks)
  std::vector<std::uint32_t> places_;
  const RowLoop* loop_ = &one_thread();
};

}  // namespace stepwise
