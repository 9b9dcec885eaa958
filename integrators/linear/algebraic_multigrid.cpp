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

// Symmetrized strong-connection graph of A as adjacency lists (CSR)
struct Graph {
  std::vector<int> start, neighbour;
};

Graph strength_graph(const Matrix& A, Eigen::Index block) {
  // Node I holds the unknowns [block I, block (I + 1)); |A_IJ|_F^2 is summed
  // block column by block column, each column's entries in increasing row
  const auto nodes = static_cast<std::size_t>(A.rows() / block);
  std::vector<double> diagonal(nodes, 0.0), square(nodes, 0.0);
  for (Eigen::Index j = 0; j < A.outerSize(); ++j)
    for (Matrix::InnerIterator it(A, j); it; ++it)
      if (it.row() / block == j / block)
        diagonal[static_cast<std::size_t>(j / block)] += it.value() * it.value();
  for (double& d : diagonal) d = std::sqrt(d);  // |A_II|_F
  // Strong pairs (I, J) of each block column J, both ways round
  std::vector<int> seen(nodes, -1), touched;
  std::vector<std::pair<int, int>> edges;
  for (Eigen::Index first = 0; first < A.outerSize(); first += block) {
    const auto J = static_cast<int>(first / block);
    touched.clear();
    for (Eigen::Index j = first; j < first + block; ++j)
      for (Matrix::InnerIterator it(A, j); it; ++it) {
        const auto I = static_cast<std::size_t>(it.row() / block);
        if (seen[I] != J) {
          seen[I] = J;
          square[I] = 0.0;
          touched.push_back(static_cast<int>(I));
        }
        square[I] += it.value() * it.value();
      }
    for (const int I : touched)
      if (I != J && std::sqrt(square[static_cast<std::size_t>(I)]) >=
                        strength_threshold * std::sqrt(diagonal[static_cast<std::size_t>(I)] *
                                                       diagonal[static_cast<std::size_t>(J)])) {
        edges.emplace_back(I, J);
        edges.emplace_back(J, I);
      }
  }
  // Adjacency lists by counting, each sorted and without repeats
  Graph graph;
  graph.start.assign(nodes + 1, 0);
  for (const auto& edge : edges) ++graph.start[static_cast<std::size_t>(edge.first) + 1];
  for (std::size_t I = 0; I < nodes; ++I) graph.start[I + 1] += graph.start[I];
  std::vector<int> next(graph.start.begin(), graph.start.end() - 1);
  std::vector<int> neighbour(edges.size());
  for (const auto& [I, J] : edges) neighbour[static_cast<std::size_t>(next[I]++)] = J;
  graph.neighbour.reserve(edges.size());
  for (std::size_t I = 0; I < nodes; ++I) {
    const auto begin = neighbour.begin() + graph.start[I],
               end = neighbour.begin() + graph.start[I + 1];
    std::sort(begin, end);
    graph.start[I] = static_cast<int>(graph.neighbour.size());
    graph.neighbour.insert(graph.neighbour.end(), begin, std::unique(begin, end));
  }
  graph.start[nodes] = static_cast<int>(graph.neighbour.size());
  return graph;
}

// Aggregate index of every node (-1: isolated, left to the smoother); returns the count
int aggregate(const Graph& graph, std::vector<int>& of) {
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
  std::vector<int> joined = of;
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

// D_B^-1, D_B the block-diagonal part of A (blocks of `block` unknowns; 1:
// its diagonal), each block's inverse by columns, block after block.  Block
// Jacobi relaxes a particle's components together, where point Jacobi
// smooths poorly across them (a slanted spring's k d d^T couples them); it
// halved the Krylov iterations on the stiff cloths (stiff_scale_benchmark).
// A block that LU finds singular or ill-conditioned (rcond < 1e-12) keeps its
// diagonal's inverse (the diagonal is nonzero).
void block_diagonal_inverse(const Matrix& A, Eigen::Index block, std::vector<double>& inverse) {
  const Eigen::Index size = block * block;
  inverse.assign(static_cast<std::size_t>(A.rows() * block), 0.0);
  for (Eigen::Index j = 0; j < A.outerSize(); ++j)
    for (Matrix::InnerIterator it(A, j); it; ++it)
      if (it.row() / block == j / block)
        inverse[static_cast<std::size_t>(j / block * size + j % block * block + it.row() % block)] =
            it.value();
  if (block == 1) {
    for (double& d : inverse) d = 1.0 / d;
    return;
  }
  Eigen::MatrixXd D(block, block), D_inverse(block, block);
  Eigen::FullPivLU<Eigen::MatrixXd> lu(block, block);
  for (auto first = inverse.begin(); first != inverse.end(); first += size) {
    std::copy(first, first + size, D.data());
    lu.compute(D);
    if (lu.isInvertible() && lu.rcond() >= 1e-12) {
      D_inverse = lu.inverse();
      // A symmetric block's inverse is made symmetric (LU's is to round-off
      // only): CG needs a symmetric V-cycle
      if (D == D.transpose()) D_inverse = 0.5 * (D_inverse + D_inverse.transpose());
    } else {
      D_inverse = D.diagonal().cwiseInverse().asDiagonal();
    }
    std::copy(D_inverse.data(), D_inverse.data() + size, first);
  }
}

// x = W r, or x += W r, W block diagonal (its blocks as above)
template <int B>
void block_diagonal_product(const std::vector<double>& W, const Eigen::VectorXd& r,
                            Eigen::VectorXd& x, bool add, Eigen::Index runtime_block = 0) {
  const Eigen::Index block = B > 0 ? B : runtime_block;
  if (!add) x.resize(r.size());
  for (Eigen::Index first = 0; first < r.size(); first += block) {
    const double* W_I = W.data() + first * block;
    for (Eigen::Index a = 0; a < block; ++a) {
      double sum = 0.0;
      for (Eigen::Index c = 0; c < block; ++c) sum += W_I[c * block + a] * r[first + c];
      x[first + a] = add ? x[first + a] + sum : sum;
    }
  }
}
void block_diagonal_product(Eigen::Index block, const std::vector<double>& W,
                            const Eigen::VectorXd& r, Eigen::VectorXd& x, bool add) {
  switch (block) {  // the particles' blocks with the sizes known to the compiler
    case 1:
      return block_diagonal_product<1>(W, r, x, add);
    case 2:
      return block_diagonal_product<2>(W, r, x, add);
    case 3:
      return block_diagonal_product<3>(W, r, x, add);
    default:
      return block_diagonal_product<0>(W, r, x, add, block);
  }
}

// rho(D_B^-1 A) by 15 power iterations, raised 10% to be on the safe side (a
// smoother weight above 2 / rho would amplify the stiffest error components)
double jacobi_radius(const SparseRows& A, Eigen::Index block,
                     const std::vector<double>& D_inverse) {
  Eigen::VectorXd x = Eigen::VectorXd::LinSpaced(A.rows(), 1.0, 2.0), y(A.rows()), Ax(A.rows());
  double rho = 0.0;
  for (int k = 0; k < 15; ++k) {
    A.multiply(x, Ax);
    block_diagonal_product(block, D_inverse, Ax, y, false);
    rho = y.norm() / x.norm();
    x = y / y.norm();
  }
  return 1.1 * rho;
}

}  // namespace

bool AlgebraicMultigrid::setup(const Matrix& fine, const SparseRows& fine_rows,
                               Eigen::Index block) {
  // (by blocks, fine_rows holds the blocks' missing entries too)
  assert(fine_rows.rows() == fine.rows() && fine_rows.cols() == fine.cols() &&
         fine_rows.nonzeros() >= fine.nonZeros());
  if (block < 1 || fine.rows() % block != 0) block = 1;
  block_ = block;
  levels_.clear();
  levels_.reserve(max_levels);  // levels are built in place: no reallocation moves them
  fine_ = &fine_rows;           // referenced, not copied
  const RowLoop& loop = fine_rows.loop();
  Matrix current;  // the coarse matrix of the level being built, below the fine one
  const double fine_nonzeros = static_cast<double>(std::max<Eigen::Index>(fine.nonZeros(), 1));
  double nonzeros = 0.0;
  while (true) {
    const bool finest = levels_.empty();
    const Matrix& A = finest ? fine : current;
    if (A.rows() <= coarsest_size || levels_.size() + 1 >= max_levels) break;
    const Eigen::VectorXd diagonal = A.diagonal();
    if (!(diagonal.array().abs() > 0.0).all() || !diagonal.allFinite()) return false;
    std::vector<int> of;
    const int aggregates = aggregate(strength_graph(A, block), of);
    const Eigen::Index coarse = aggregates * block;
    if (coarse == 0 || coarse > 0.8 * static_cast<double>(A.rows())) break;  // coarsening stalled

    // P0: the aggregate indicator; P = (I - W A) P0, W = omega D_B^-1 the smoother
    std::vector<Eigen::Triplet<double>> indicator;
    indicator.reserve(static_cast<std::size_t>(A.rows()));
    for (Eigen::Index i = 0; i < A.rows(); ++i)
      if (const int a = of[static_cast<std::size_t>(i / block)]; a >= 0)
        indicator.emplace_back(static_cast<int>(i), static_cast<int>(a * block + i % block), 1.0);
    Matrix P0(A.rows(), coarse);
    P0.setFromTriplets(indicator.begin(), indicator.end());
    Level& level = levels_.emplace_back();
    if (!finest) level.A.assign(current, loop, block);
    if (!smoother(finest ? fine_rows : level.A, A, level.smoother)) return false;
    std::vector<Eigen::Triplet<double>> entries;
    entries.reserve(level.smoother.size());
    for (std::size_t k = 0; k < level.smoother.size(); ++k) {
      const auto I = static_cast<Eigen::Index>(k) / (block * block),
                 column = static_cast<Eigen::Index>(k) / block % block,
                 row = static_cast<Eigen::Index>(k) % block;
      entries.emplace_back(static_cast<int>(I * block + row), static_cast<int>(I * block + column),
                           level.smoother[k]);
    }
    Matrix W(A.rows(), A.rows());
    W.setFromTriplets(entries.begin(), entries.end());
    Matrix AP0 = A * P0;
    Matrix P = P0 - W * AP0;
    P.prune(0.0);
    const Matrix R = P.transpose();
    level.P.assign(P, loop, block);
    level.R.assign(R, loop, block);
    Matrix coarse_A = R * (A * P);
    coarse_A.prune(0.0);
    if (!finest) {  // the finest level works on the caller's b and x
      level.x.resize(A.rows());
      level.b.resize(A.rows());
    }
    level.residual.resize(A.rows());
    nonzeros += static_cast<double>(A.nonZeros());
    current.swap(coarse_A);  // A refers to current: its last use (Eigen's swap copies nothing)
  }
  const Matrix& A = levels_.empty() ? fine : current;
  nonzeros += static_cast<double>(A.nonZeros());
  operator_complexity_ = nonzeros / fine_nonzeros;
  coarsest_b_.resize(A.rows());
  coarsest_x_.resize(A.rows());
  coarsest_residual_.resize(A.rows());
  coarsest_exact_ = A.rows() <= dense_coarsest_limit;
  if (coarsest_exact_) {
    coarsest_.compute(Eigen::MatrixXd(A));
    // PartialPivLU does not stop on a zero pivot: test the pivots' spread
    const Eigen::VectorXd pivots = coarsest_.matrixLU().diagonal().cwiseAbs();
    return pivots.allFinite() && pivots.minCoeff() > static_cast<double>(A.rows()) *
                                                         std::numeric_limits<double>::epsilon() *
                                                         pivots.maxCoeff();
  }
  // Coarsening stalled on a large matrix (weak couplings everywhere): the
  // diagonal dominates, so smoother sweeps stand in for the coarse solve
  const Eigen::VectorXd diagonal = A.diagonal();
  if (!(diagonal.array().abs() > 0.0).all() || !diagonal.allFinite()) return false;
  coarsest_A_.assign(A, loop, block);
  return smoother(coarsest_A_, A, coarsest_smoother_);
}

bool AlgebraicMultigrid::smoother(const SparseRows& A_rows, const Matrix& A,
                                  std::vector<double>& W) const {
  block_diagonal_inverse(A, block_, W);
  const double omega = 4.0 / (3.0 * jacobi_radius(A_rows, block_, W));
  if (!std::isfinite(omega) || !(omega > 0.0)) return false;
  for (double& w : W) w *= omega;
  return std::all_of(W.begin(), W.end(), [](double w) { return std::isfinite(w); });
}

void AlgebraicMultigrid::cycle(std::size_t l, const Eigen::VectorXd& b, Eigen::VectorXd& x) const {
  if (l == levels_.size()) {
    if (coarsest_exact_) {
      x = coarsest_.solve(b);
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
  cycle(0, b, x);
}

}  // namespace stepwise
