#pragma once
// A sparse matrix of B x B blocks by block rows (B = 1: by rows), and the
// two products the multigrid's setup takes with such matrices: C = A B and
// C = A^T.  Each block is B^2 values by columns; a block's missing entries
// are zeros.  The arrays are kept between calls: a product into a matrix of
// no more blocks than before allocates nothing (the implicit methods set the
// multigrid up again for each Jacobian).
//
// By blocks a product reads one index per B^2 values and multiplies B x B
// blocks, where Eigen's sparse product of the same matrices by entries reads
// an index and scatters into an accumulator for every value (on the
// 128 x 128 cloth's velocity system the multigrid's setup took half the
// linearized step by Eigen's products, stiff_scale_benchmark).

#include <Eigen/SparseCore>
#include <cstdint>
#include <vector>

namespace stepwise {

struct BlockRows {
  Eigen::Index block = 1;                       // B
  Eigen::Index block_rows = 0, block_cols = 0;  // the matrix is B block_rows x B block_cols
  // Block row I holds blocks [start[I], start[I + 1]), at block columns
  // column[k] in increasing order, with values value[B^2 k, B^2 (k + 1))
  std::vector<int> start{0}, column;
  std::vector<double> value;

  Eigen::Index rows() const { return block * block_rows; }
  Eigen::Index cols() const { return block * block_cols; }
  Eigen::Index blocks() const { return static_cast<Eigen::Index>(column.size()); }
  const double* at(int k) const { return value.data() + block * block * k; }
};

// Scratch of to_block_rows: one entry per block row
struct BlockRowsWork {
  std::vector<int> seen, next;
};

// out = A by B x B blocks (A compressed or not; its rows and columns
// multiples of B); returns the number of A's entries (out's blocks hold
// out.blocks() B^2 values, the rest zeros).  With `places`, A compressed
// and out.value shorter than 2^32, places[k] is where A's k-th stored value
// went in out.value (else places is left empty).
Eigen::Index to_block_rows(const Eigen::SparseMatrix<double>& A, Eigen::Index block, BlockRows& out,
                           BlockRowsWork& work, std::vector<std::uint32_t>* places = nullptr);

// Scratch of a product: one entry per block column of the result
struct BlockProductWork {
  std::vector<int> place;    // where block column L sits in the row being summed, or -1
  std::vector<int> columns;  // of the row being summed, in the order first reached
  std::vector<double> sum;   // their blocks' sums
};

// C = A B (A's block columns = B's block rows, the same B).  Gustavson's
// algorithm by block rows: row I of C sums A_IJ B_JL over A's row I in
// increasing J, each block product over its inner index in increasing order.
// C's blocks that come out all zero are dropped.
void multiply(const BlockRows& A, const BlockRows& B, BlockRows& C, BlockProductWork& work);

// T = A^T (each block transposed), by counting: T's block columns increasing
void transpose(const BlockRows& A, BlockRows& T);

// The dense matrix (for the multigrid's coarsest level), into `dense`'s
// storage where it is of that size
void to_dense(const BlockRows& A, Eigen::MatrixXd& dense);
Eigen::MatrixXd to_dense(const BlockRows& A);

}  // namespace stepwise
