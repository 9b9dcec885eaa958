#pragma once
// Sparse Cholesky factorization M = P^T L L^T P of a symmetric positive
// definite matrix made of B x B blocks (B = 2 or 3: a particle's velocities
// in 2D or 3D; B = 1: any matrix), computed block by block.  It is the up-looking algorithm of
// Davis, "Direct Methods for Sparse Linear Systems" (SIAM 2006, section 4.2,
// cs_chol) on the graph of the blocks, with every scalar operation made a
// B x B one:
//   for each block row k (in the order P):
//     the pattern of row k of L is the reach of A's column k in the
//       elimination tree (cs_ereach);
//     X_i = A_ik^T, then for each i of that reach in topological order:
//       L_ki = X_i L_ii^-T,   X_r -= L_ki L_ri^T  for the blocks L_ri of column i,
//     L_kk = chol(A_kk - sum_i L_ki L_ki^T), and L_kk^-1 kept for the
//       products above and the solves.
// A B x B product does 2 B^3 flops for one index lookup where the scalar
// factorization does 2: on the velocity system of the 32 x 32 stiff cloth
// (the same 15 Mflop) it took about a quarter of the time of Eigen's scalar
// SimplicialLLT (README, "Which method for which stiffness").  P is Eigen's
// approximate minimum degree ordering of the block graph.
//
// The analysis (ordering, elimination tree, L's pattern, where each entry of
// M goes) holds for M's pattern; factorize() and solve() allocate nothing.
// solve() writes the object's work space: one solve at a time.

#include <Eigen/SparseCore>
#include <cstddef>
#include <vector>

namespace stepwise {

class BlockCholesky {
 public:
  using Matrix = Eigen::SparseMatrix<double>;  // column-major, compressed

  // Analyze M's pattern (both triangles stored, symmetric) in blocks of
  // B = 1, 2 or 3.  False, and nothing analyzed, for another B, or an M that
  // is empty, not square, not compressed or not of a multiple of B rows.
  bool analyze(const Matrix& M, int B);
  // Factor M, of the analyzed pattern.  False if M is not positive definite
  // (a pivot block was not, or was not finite) or not of that pattern's
  // size; solve() then may not be called.
  bool factorize(const Matrix& M);
  // x = M^-1 b with the last factorization, which succeeded; x and b may alias.
  void solve(const Eigen::VectorXd& b, Eigen::VectorXd& x) const;

  bool analyzed() const { return B_ > 0; }
  // L's stored scalars (its blocks' B^2 each, the diagonal blocks' upper
  // triangles as zeros)
  std::size_t factor_entries() const { return l_row_.size() * static_cast<std::size_t>(B_ * B_); }

 private:
  template <int B>
  bool factorize_blocks(const Matrix& M);
  template <int B>
  void solve_blocks(const Eigen::VectorXd& b, Eigen::VectorXd& x) const;

  int B_ = 0;
  Eigen::Index blocks_ = 0, nonzeros_ = 0;  // M's blocks a side and stored entries
  bool factored_ = false;                   // the last factorization succeeded
  std::vector<int> old_of_;                 // the block of M at position k of the order P
  // A's upper blocks by column of the order: column k's blocks (i <= k)
  // start at a_start_[k]; each has its row block a_row_ and its B^2 slots in
  // M's values, column-major (-1: not stored, zero)
  std::vector<int> a_start_, a_row_;
  std::vector<Eigen::Index> a_slot_;
  std::vector<int> parent_;           // the elimination tree (-1: a root)
  std::vector<int> l_start_, l_row_;  // L's blocks by column, the diagonal first
  std::vector<double> l_values_;      // B^2 a block, column-major
  std::vector<double> l_inverse_;     // L_kk^-1 of each diagonal block
  // Work space of factorize(): the reach, its marks, the next free block of
  // each column, the row being computed (B^2 a block, zero between rows);
  // of solve(): the permuted vector
  std::vector<int> stack_, mark_, next_;
  std::vector<double> x_;
  mutable std::vector<double> w_;
};

}  // namespace stepwise
