#include "algebraic_multigrid.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <span>

namespace stepwise {
namespace {

using Matrix = AlgebraicMultigrid::Matrix;

constexpr double strength_threshold = 0.08;  // theta
constexpr Eigen::Index coarsest_size = 300;
constexpr Eigen::Index dense_coarsest_limit = 500;  // a larger coarsest level gets smoother sweeps
constexpr int coarsest_sweeps = 10;
constexpr std::size_t max_levels = 12;
constexpr int smoothing_sweeps = 2;

// The Frobenius norm of a block
double norm(const BlockRows& A, int k) {
  const double* a = A.at(k);
  double square = 0.0;
  for (Eigen::Index e = 0; e < A.block * A.block; ++e) square += a[e] * a[e];
  return std::sqrt(square);
}

// Where block row I's diagonal block is, or -1
int diagonal_block(const BlockRows& A, Eigen::Index I) {
  const int* first = A.column.data() + A.start[I];
  const int* last = A.column.data() + A.start[I + 1];
  const int* at = std::lower_bound(first, last, static_cast<int>(I));
  return at != last && *at == I ? static_cast<int>(at - A.column.data()) : -1;
}

// Every diagonal entry of A stored, nonzero and finite
bool usable_diagonal(const BlockRows& A) {
  for (Eigen::Index I = 0; I < A.block_rows; ++I) {
    const int k = diagonal_block(A, I);
    if (k < 0) return false;
    for (Eigen::Index r = 0; r < A.block; ++r)
      if (const double a = A.at(k)[(A.block + 1) * r]; !std::isfinite(a) || a == 0.0) return false;
  }
  return true;
}

// The symmetrized strong-connection graph of A as adjacency lists (CSR)
// into graph.start and graph.neighbour
void strength_graph(const BlockRows& A, AlgebraicMultigrid::GraphWork& graph) {
  // Node I holds the unknowns [B I, B (I + 1)): I ~ J when
  // |A_IJ|_F >= theta sqrt(|A_II|_F |A_JJ|_F), either way round
  const auto nodes = static_cast<std::size_t>(A.block_rows);
  std::vector<double>& diagonal = graph.diagonal;
  diagonal.assign(nodes, 0.0);
  for (std::size_t I = 0; I < nodes; ++I)
    if (const int k = diagonal_block(A, static_cast<Eigen::Index>(I)); k >= 0)
      diagonal[I] = norm(A, k);
  std::vector<std::pair<int, int>>& edges = graph.edges;
  edges.clear();
  for (std::size_t I = 0; I < nodes; ++I)
    for (int k = A.start[I]; k < A.start[I + 1]; ++k)
      if (const auto J = static_cast<std::size_t>(A.column[k]);
          J != I && norm(A, k) >= strength_threshold * std::sqrt(diagonal[I] * diagonal[J])) {
        edges.emplace_back(static_cast<int>(I), static_cast<int>(J));
        edges.emplace_back(static_cast<int>(J), static_cast<int>(I));
      }
  // Adjacency lists by counting, each sorted and without repeats
  std::vector<int>& start = graph.start;
  start.assign(nodes + 1, 0);
  for (const auto& edge : edges) ++start[static_cast<std::size_t>(edge.first) + 1];
  for (std::size_t I = 0; I < nodes; ++I) start[I + 1] += start[I];
  graph.next.assign(start.begin(), start.end() - 1);
  std::vector<int>& unsorted = graph.unsorted;
  unsorted.resize(edges.size());
  for (const auto& [I, J] : edges) unsorted[static_cast<std::size_t>(graph.next[I]++)] = J;
  graph.neighbour.clear();
  for (std::size_t I = 0; I < nodes; ++I) {
    const auto begin = unsorted.begin() + start[I], end = unsorted.begin() + start[I + 1];
    std::sort(begin, end);
    start[I] = static_cast<int>(graph.neighbour.size());
    graph.neighbour.insert(graph.neighbour.end(), begin, std::unique(begin, end));
  }
  start[nodes] = static_cast<int>(graph.neighbour.size());
}

// Aggregate index of every node (-1: isolated, left to the smoother); returns the count
int aggregate(AlgebraicMultigrid::GraphWork& graph, std::vector<int>& of) {
  const int n = static_cast<int>(graph.start.size()) - 1;
  constexpr int unassigned = -2, isolated = -1;
  of.assign(static_cast<std::size_t>(n), unassigned);
  const auto neighbours = [&](int i) {
    return std::span<const int>(graph.neighbour.data() + graph.start[i],
                                graph.neighbour.data() + graph.start[i + 1]);
  };
  int count = 0;
  // Pass 1: a node none of whose neighbours is taken seeds an aggregate of them all
  for (int i = 0; i < n; ++i) {
    if (of[i] != unassigned) continue;
    if (neighbours(i).empty()) {
      of[i] = isolated;
      continue;
    }
    const auto around = neighbours(i);
    if (std::any_of(around.begin(), around.end(), [&](int j) { return of[j] >= 0; })) continue;
    of[i] = count;
    for (int j : around) of[j] = count;
    ++count;
  }
  // Pass 2: the rest join a neighbouring aggregate of pass 1
  std::vector<int>& joined = graph.joined;
  joined = of;
  for (int i = 0; i < n; ++i) {
    if (of[i] != unassigned) continue;
    for (int j : neighbours(i))
      if (of[j] >= 0) {
        joined[i] = of[j];
        break;
      }
  }
  of.swap(joined);
  // Pass 3: leftovers aggregate with their unassigned neighbours
  for (int i = 0; i < n; ++i) {
    if (of[i] != unassigned) continue;
    of[i] = count;
    for (int j : neighbours(i))
      if (of[j] == unassigned) of[j] = count;
    ++count;
  }
  return count;
}

// D_B^-1, D_B the block-diagonal part of A (a node's B x B block; B = 1:
// its diagonal), each block's inverse by columns, block after block.  Block
// Jacobi relaxes a particle's components together, where point Jacobi
// smooths poorly across them (a slanted spring's k d d^T couples them); it
// halved the Krylov iterations on the stiff cloths (stiff_scale_benchmark).
// A block that LU finds singular or ill-conditioned (rcond < 1e-12) keeps its
// diagonal's inverse.  A's diagonal is usable (above).
template <int B>
void block_diagonal_inverse(const BlockRows& A, std::vector<double>& inverse) {
  using Block = Eigen::Matrix<double, B, B>;  // fixed size: no allocation a block
  inverse.resize(static_cast<std::size_t>(A.block_rows * B * B));
  Eigen::FullPivLU<Block> lu;
  for (Eigen::Index I = 0; I < A.block_rows; ++I) {
    const Block D = Eigen::Map<const Block>(A.at(diagonal_block(A, I)));
    Block D_inverse;
    if (B == 1) {
      D_inverse(0, 0) = 1.0 / D(0, 0);
    } else if (lu.compute(D); lu.isInvertible() && lu.rcond() >= 1e-12) {
      D_inverse = lu.inverse();
      // A symmetric block's inverse is made symmetric (LU's is to round-off
      // only): CG needs a symmetric V-cycle (the coarse levels' blocks, from
      // the products, are symmetric to round-off)
      if (D == D.transpose()) D_inverse = (0.5 * (D_inverse + D_inverse.transpose())).eval();
    } else {
      D_inverse = D.diagonal().cwiseInverse().asDiagonal();
    }
    Eigen::Map<Block>(inverse.data() + I * B * B) = D_inverse;
  }
}
void block_diagonal_inverse(const BlockRows& A, std::vector<double>& inverse) {
  // The multigrid's blocks are of 1, 2 or 3 unknowns (setup)
  if (A.block == 3) return block_diagonal_inverse<3>(A, inverse);
  if (A.block == 2) return block_diagonal_inverse<2>(A, inverse);
  assert(A.block == 1);
  block_diagonal_inverse<1>(A, inverse);
}

// x = W r, or x += W r, W block diagonal (its blocks as above)
template <int B>
void block_diagonal_product(const std::vector<double>& W, const Eigen::VectorXd& r,
                            Eigen::VectorXd& x, bool add) {
  if (!add) x.resize(r.size());
  for (Eigen::Index first = 0; first < r.size(); first += B) {
    const double* W_I = W.data() + first * B;
    for (Eigen::Index a = 0; a < B; ++a) {
      double sum = 0.0;
      for (Eigen::Index c = 0; c < B; ++c) sum += W_I[c * B + a] * r[first + c];
      x[first + a] = add ? x[first + a] + sum : sum;
    }
  }
}
void block_diagonal_product(Eigen::Index block, const std::vector<double>& W,
                            const Eigen::VectorXd& r, Eigen::VectorXd& x, bool add) {
  // The multigrid's blocks are of 1, 2 or 3 unknowns (setup)
  if (block == 3) return block_diagonal_product<3>(W, r, x, add);
  if (block == 2) return block_diagonal_product<2>(W, r, x, add);
  assert(block == 1);
  block_diagonal_product<1>(W, r, x, add);
}

// rho(D_B^-1 A) by 15 power iterations, raised 10% to be on the safe side (a
// smoother weight above 2 / rho would amplify the stiffest error components)
// (x, y, Ax: work vectors)
double jacobi_radius(const SparseRows& A, Eigen::Index block, const std::vector<double>& D_inverse,
                     Eigen::VectorXd& x, Eigen::VectorXd& y, Eigen::VectorXd& Ax) {
  x.setLinSpaced(A.rows(), 1.0, 2.0);
  double rho = 0.0;
  for (int k = 0; k < 15; ++k) {
    A.multiply(x, Ax);
    block_diagonal_product(block, D_inverse, Ax, y, false);
    rho = y.norm() / x.norm();
    x = y / y.norm();
  }
  return 1.1 * rho;
}

// P = (I - W A) P0, P0 the aggregate indicator (block (I, of[I]) = I_B for
// an aggregated node I), W = omega D_B^-1 the smoother: block row I is
// P0's minus W_I sum_{J in row I, of[J] = a} A_IJ at each aggregate a, the
// sums in increasing J.  Blocks that come out all zero are dropped.
void prolongation(const BlockRows& A, const std::vector<int>& of, Eigen::Index aggregates,
                  const std::vector<double>& W, BlockRows& P, BlockProductWork& work) {
  const Eigen::Index B = A.block, area = B * B;
  P.block = B;
  P.block_rows = A.block_rows;
  P.block_cols = aggregates;
  P.start.resize(static_cast<std::size_t>(A.block_rows) + 1);
  P.start[0] = 0;
  P.column.clear();
  P.value.clear();
  work.place.assign(static_cast<std::size_t>(aggregates), -1);
  // at most 3 x 3 (setup), on the stack
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 3, 3> block(B, B);
  for (Eigen::Index I = 0; I < A.block_rows; ++I) {
    work.columns.clear();
    for (int k = A.start[I]; k < A.start[I + 1]; ++k) {
      const int a = of[static_cast<std::size_t>(A.column[k])];
      if (a < 0) continue;
      int& place = work.place[static_cast<std::size_t>(a)];
      if (place < 0) {
        place = static_cast<int>(work.columns.size());
        work.columns.push_back(a);
        work.sum.resize(work.columns.size() * static_cast<std::size_t>(area));
        std::fill_n(work.sum.end() - area, area, 0.0);
      }
      double* sum = work.sum.data() + area * place;
      const double* A_IJ = A.at(k);
      for (Eigen::Index e = 0; e < area; ++e) sum[e] += A_IJ[e];
    }
    std::sort(work.columns.begin(), work.columns.end());
    const Eigen::Map<const Eigen::MatrixXd> W_I(W.data() + I * area, B, B);
    for (const int a : work.columns) {
      int& place = work.place[static_cast<std::size_t>(a)];
      block.noalias() =
          -W_I * Eigen::Map<const Eigen::MatrixXd>(work.sum.data() + area * place, B, B);
      place = -1;
      if (a == of[static_cast<std::size_t>(I)]) block.diagonal().array() += 1.0;
      if ((block.array() == 0.0).all()) continue;
      P.column.push_back(a);
      P.value.insert(P.value.end(), block.data(), block.data() + area);
    }
    P.start[static_cast<std::size_t>(I) + 1] = static_cast<int>(P.column.size());
  }
}

}  // namespace

bool AlgebraicMultigrid::setup(const Matrix& fine, const SparseRows& fine_rows,
                               Eigen::Index block) {
  ready_ = build(fine, fine_rows, block);
  if (!ready_) levels_.clear();  // no stale level outlives a failed setup
  return ready_;
}

bool AlgebraicMultigrid::build(const Matrix& fine, const SparseRows& fine_rows,
                               Eigen::Index block) {
  assert(fine_rows.rows() == fine.rows() && fine_rows.cols() == fine.cols());
  if (block < 1 || block > 3 || fine.rows() % block != 0) block = 1;
  block_ = block;
  fine_ = &fine_rows;  // referenced, not copied
  const RowLoop& loop = fine_rows.loop();
  // The fine matrix by blocks: fine_rows's own storage when it keeps them
  const BlockRows* A = &fine_rows.blocks();
  if (A->block != block) {
    to_block_rows(fine, block, fine_blocks_, block_work_);
    A = &fine_blocks_;
  }
  const double fine_entries = static_cast<double>(std::max<std::size_t>(A->value.size(), 1));
  double entries = 0.0;
  // levels_ keeps its levels' arrays from the last setup: each level's are
  // swapped into the scratch matrices it is built in (their sizes fit), and
  // back
  std::size_t used = 0;
  while (true) {
    const bool finest = used == 0;
    if (!usable_diagonal(*A)) return false;
    if (A->rows() <= coarsest_size || used + 1 >= max_levels) break;
    strength_graph(*A, graph_work_);
    const int aggregates = aggregate(graph_work_, aggregate_of_);
    if (aggregates == 0 || aggregates * block > 0.8 * static_cast<double>(A->rows()))
      break;  // coarsening stalled
    if (used == levels_.size()) levels_.emplace_back();
    Level& level = levels_[used++];
    if (!finest) {  // the coarse matrix built below the level above
      level.A.assign(coarse_, loop);
      A = &level.A.blocks();
    }
    if (power_work_.size() < used) power_work_.resize(used);
    if (!smoother(finest ? fine_rows : level.A, *A, level.smoother, power_work_[used - 1]))
      return false;
    level.P.assign(P_, loop);  // P_ and R_ take this level's last arrays
    level.R.assign(R_, loop);
    prolongation(*A, aggregate_of_, aggregates, level.smoother, P_, product_work_);
    transpose(P_, R_);
    // A_c = R (A P), Galerkin, in the next level's last arrays where it had one
    if (used < levels_.size()) levels_[used].A.assign(coarse_, loop);
    multiply(*A, P_, AP_, product_work_);
    multiply(R_, AP_, coarse_, product_work_);
    level.P.assign(P_, loop);
    level.R.assign(R_, loop);
    if (!finest) {  // the finest level works on the caller's b and x
      level.x.resize(A->rows());
      level.b.resize(A->rows());
    }
    level.residual.resize(A->rows());
    entries += static_cast<double>(A->value.size());
    A = &coarse_;
  }
  levels_.resize(used);
  entries += static_cast<double>(A->value.size());
  operator_complexity_ = entries / fine_entries;
  const Eigen::Index n = A->rows();
  coarsest_b_.resize(n);
  coarsest_x_.resize(n);
  coarsest_residual_.resize(n);
  coarsest_exact_ = n <= dense_coarsest_limit;
  if (coarsest_exact_) {
    to_dense(*A, coarsest_lu_);
    if (!coarsest_lu_.allFinite()) return false;
    // LU with partial pivoting in place, by the kernel of Eigen's
    // PartialPivLU (Eigen/src/LU/PartialPivLU.h): PartialPivLU::compute
    // also takes the matrix's L1 norm, into a new row of column sums each call
    coarsest_pivots_.resize(n);
    Eigen::Transpositions<Eigen::Dynamic>::StorageIndex swaps = 0;
    Eigen::internal::partial_lu_inplace(coarsest_lu_, coarsest_pivots_, swaps);
    // The kernel does not stop on a zero pivot: test the pivots' spread
    const auto pivots = coarsest_lu_.diagonal().cwiseAbs();
    return pivots.allFinite() && pivots.minCoeff() > static_cast<double>(n) *
                                                         std::numeric_limits<double>::epsilon() *
                                                         pivots.maxCoeff();
  }
  // Coarsening stalled on a large matrix (weak couplings everywhere): the
  // diagonal dominates, so smoother sweeps stand in for the coarse solve
  if (A != &coarse_) coarse_ = *A;  // the fine matrix itself: copied
  coarsest_A_.assign(coarse_, loop);
  if (power_work_.size() <= used) power_work_.resize(used + 1);
  return smoother(coarsest_A_, coarsest_A_.blocks(), coarsest_smoother_, power_work_[used]);
}

bool AlgebraicMultigrid::smoother(const SparseRows& A_rows, const BlockRows& A,
                                  std::vector<double>& W, PowerWork& work) const {
  block_diagonal_inverse(A, W);
  const double omega = 4.0 / (3.0 * jacobi_radius(A_rows, block_, W, work.x, work.y, work.Ax));
  if (!std::isfinite(omega) || !(omega > 0.0)) return false;
  for (double& w : W) w *= omega;
  return std::all_of(W.begin(), W.end(), [](double w) { return std::isfinite(w); });
}

void AlgebraicMultigrid::cycle(std::size_t l, const Eigen::VectorXd& b, Eigen::VectorXd& x) const {
  if (l == levels_.size()) {
    if (coarsest_exact_) {
      // P A = L U: x = U^-1 L^-1 P b
      x.noalias() = coarsest_pivots_ * b;
      coarsest_lu_.triangularView<Eigen::UnitLower>().solveInPlace(x);
      coarsest_lu_.triangularView<Eigen::Upper>().solveInPlace(x);
      return;
    }
    block_diagonal_product(block_, coarsest_smoother_, b, x, false);
    for (int sweep = 1; sweep < coarsest_sweeps; ++sweep) {
      coarsest_A_.residual(b, x, coarsest_residual_);
      block_diagonal_product(block_, coarsest_smoother_, coarsest_residual_, x, true);
    }
    return;
  }
  const Level& level = levels_[l];
  const SparseRows& A = l == 0 ? *fine_ : level.A;
  Eigen::VectorXd& residual = level.residual;
  // Pre-smoothing from x = 0: the first sweep is x = W b
  block_diagonal_product(block_, level.smoother, b, x, false);
  for (int sweep = 1; sweep < smoothing_sweeps; ++sweep) {
    A.residual(b, x, residual);
    block_diagonal_product(block_, level.smoother, residual, x, true);
  }
  // Coarse correction: x += P A_c^{-1} R (b - A x)
  A.residual(b, x, residual);
  const bool last = l + 1 == levels_.size();
  Eigen::VectorXd& coarse_b = last ? coarsest_b_ : levels_[l + 1].b;
  Eigen::VectorXd& coarse_x = last ? coarsest_x_ : levels_[l + 1].x;
  level.R.multiply(residual, coarse_b);
  cycle(l + 1, coarse_b, coarse_x);
  level.P.add_product(coarse_x, x);
  // Post-smoothing
  for (int sweep = 0; sweep < smoothing_sweeps; ++sweep) {
    A.residual(b, x, residual);
    block_diagonal_product(block_, level.smoother, residual, x, true);
  }
}

void AlgebraicMultigrid::apply(const Eigen::VectorXd& b, Eigen::VectorXd& x) const {
  assert(ready_);
  cycle(0, b, x);
}

}  // namespace stepwise
