#pragma once
// Smoothed-aggregation algebraic multigrid (Vanek, Mandel & Brezina,
// "Algebraic multigrid by smoothed aggregation for second and fourth order
// elliptic problems", Computing 56, 1996), used as the preconditioner of the
// Krylov solve of the implicit methods' Newton matrices.
//
// Setup, from the matrix alone (no geometry):
//   strength:    i ~ j  when |a_ij| >= theta sqrt(|a_ii a_jj|), theta = 0.08,
//                symmetrized (either direction counts);
//   aggregates:  greedy, in three passes (a node with no aggregated strong
//                neighbour seeds an aggregate with its neighbours; the rest
//                join a neighbouring aggregate; leftovers aggregate among
//                themselves); a node with no strong neighbour is left to the
//                smoother;
//   smoother:    block Jacobi, W = omega D_B^-1, D_B the diagonal blocks of
//                A (a node's block x block unknowns: its components
//                relaxed together), omega = 4 / (3 rho), rho the spectral
//                radius of D_B^-1 A by power iteration;
//   prolongation P = (I - W A) P0, P0 the 0/1 aggregate indicator (per
//                component of a block);
//   coarse matrix A_c = P^T A P (Galerkin), until 300 unknowns or coarsening
//                stalls; the coarsest is solved by dense LU (by smoother
//                sweeps if coarsening stalled above 500 unknowns).
// Apply: one V-cycle from x = 0 with two smoother sweeps, x += W (b - A x),
// before and after the coarse correction.  The V-cycle is
// a fixed linear operator, as BiCGSTAB (bicgstab.hpp) requires of a preconditioner.
// Its products with A, P and R are taken by (block) rows (sparse_rows.hpp),
// on the threads of the fine matrix's loop where they are large.  The
// setup's products (A P0, W A P0, R A P) run by blocks (block_rows.hpp) on
// one thread.  A setup builds into the arrays of the last one: once they
// have grown to the pattern's sizes (a few steps of a scene), it allocates
// nothing (tested in implicit_cloth_test.cpp, on a hierarchy whose coarsest
// level has at most 300 unknowns; Eigen's blocked LU of a larger one, where
// coarsening stalls, may take its products' work arrays from the heap).
//
// Its cost grows linearly with the unknowns; on the matrices of implicit
// steps of elastic scenes, I + h^2 M^-1 K and the like, the number of Krylov
// iterations it leaves hardly grows with the size, where the Jacobi
// preconditioner's grows with the square root of the condition number.

#include <Eigen/Dense>
#include <Eigen/SparseCore>
#include <utility>
#include <vector>

#include "bicgstab.hpp"
#include "sparse_rows.hpp"

namespace stepwise {

class AlgebraicMultigrid final : public Preconditioner {
 public:
  using Matrix = Eigen::SparseMatrix<double>;

  // Build the hierarchy for A (square, nonzero diagonal) whose unknowns come
  // in blocks of `block` consecutive ones (the components of a particle:
  // 1, 2 or 3; another size counts as 1), aggregated together; A_rows is A
  // by rows, whose loop the V-cycle's products run on (A itself is read
  // only if A_rows is not stored by blocks of that size).  False if A has a
  // zero or non-finite diagonal entry or the coarsest matrix is singular.
  // A_rows is referenced, not copied: it must outlive the multigrid's use
  // (A need not).
  bool setup(const Matrix& A, const SparseRows& A_rows, Eigen::Index block = 1);
  bool setup(const Matrix&, SparseRows&&, Eigen::Index = 1) = delete;  // A_rows is referenced
  // x = V-cycle(b), an approximation of A^{-1} b; allocates nothing.
  void apply(const Eigen::VectorXd& b, Eigen::VectorXd& x) const override;

  std::size_t levels() const { return levels_.size() + 1; }

  // The setup's strength graph by adjacency lists (start, neighbour) and the
  // work of building it and aggregating on it, kept from setup to setup
  // (public for the setup's functions in algebraic_multigrid.cpp)
  struct GraphWork {
    std::vector<int> start, neighbour;
    std::vector<std::pair<int, int>> edges;
    std::vector<double> diagonal;
    std::vector<int> next, unsorted, joined;
  };
  // (sum of the stored values of all levels) / (those of A), by blocks
  // (their zeros counted): the work of a V-cycle in fine-matrix products.
  double operator_complexity() const { return operator_complexity_; }

 private:
  struct Level {
    SparseRows A;                            // of the coarse levels; the finest is *fine_
    SparseRows P, R;                         // R = P^T
    std::vector<double> smoother;            // W = omega D_B^-1, its blocks by columns
    mutable Eigen::VectorXd x, b, residual;  // V-cycle work, sized once (x, b: coarse levels)
  };
  // The power iteration's vectors for rho (a level's: their sizes differ)
  struct PowerWork {
    Eigen::VectorXd x, y, Ax;
  };
  bool build(const Matrix& A, const SparseRows& A_rows, Eigen::Index block);
  void cycle(std::size_t level, const Eigen::VectorXd& b, Eigen::VectorXd& x) const;
  // W = omega D_B^-1 of A by blocks (A_rows: A as the V-cycle multiplies
  // it, for rho; A's diagonal usable); false if W is not finite
  bool smoother(const SparseRows& A_rows, const BlockRows& A, std::vector<double>& W,
                PowerWork& work) const;

  bool ready_ = false;  // the last setup succeeded
  const SparseRows* fine_ = nullptr;
  Eigen::Index block_ = 1;     // of every level: a coarse node holds one aggregate's components
  std::vector<Level> levels_;  // fine to coarse, without the coarsest
  // The coarsest level: dense LU up to 500 unknowns, else (coarsening
  // stalled) 10 smoother sweeps
  bool coarsest_exact_ = true;
  Eigen::MatrixXd coarsest_lu_;  // L and U of P A = L U, in place
  Eigen::Transpositions<Eigen::Dynamic> coarsest_pivots_;
  SparseRows coarsest_A_;
  std::vector<double> coarsest_smoother_;
  mutable Eigen::VectorXd coarsest_b_, coarsest_x_, coarsest_residual_;
  // Setup's work, kept for the next setup: the fine matrix by blocks (when
  // its SparseRows keeps rows), the coarse matrix, P, R and A P being built
  BlockRows fine_blocks_, coarse_, P_, R_, AP_;
  BlockRowsWork block_work_;
  BlockProductWork product_work_;
  std::vector<int> aggregate_of_;
  GraphWork graph_work_;
  std::vector<PowerWork> power_work_;  // a level's, the coarsest's last
  double operator_complexity_ = 1.0;
};

}  // namespace stepwise
