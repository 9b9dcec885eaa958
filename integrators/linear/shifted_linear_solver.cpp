#include "shifted_linear_solver.hpp"

#include <Eigen/Dense>
#include <Eigen/SparseLU>
#include <algorithm>
#include <cmath>
#include <vector>

#include "algebraic_multigrid.hpp"
#include "bicgstab.hpp"
#include "block_cholesky.hpp"
#include "conjugate_gradient.hpp"
#include "integrators/fixed_step_method.hpp"
#include "integrators/solve_support.hpp"
#include "sparse_rows.hpp"

namespace stepwise {
namespace {

// The Krylov solvers' and the multigrid's row loops, on the system's threads
class SystemRowLoop final : public RowLoop {
 public:
  const OdeSystem* system = nullptr;  // set by each factorization, for its solves
  void run(std::size_t n, const void* body, Task task) const override {
    system->for_each_range(n, [&](std::size_t begin, std::size_t end) { task(body, begin, end); });
  }
};

}  // namespace

struct ShiftedLinearSolver::Dense {
  std::vector<double> J;  // row-major, as the system gives it
  SparseMatrixCsr W;      // the definite form, before it is scattered into J
  Eigen::MatrixXd A;
  Eigen::PartialPivLU<Eigen::MatrixXd> lu;
  Eigen::VectorXd x;
};

// The system solved is M z = r: the velocity system S dv = b2 + c Ax b1 of a
// second-order system, else A dy = b itself.  The column ordering (SparseLU's
// analyzePattern) is recomputed only when the Jacobian's pattern changes, as
// it does when contacts come and go, and so is Cholesky's analysis.  The LU
// allocates inside Eigen; the multigrid's setup (its levels, graph and
// coarsest matrix) and M by rows (M_rows) reuse their arrays, and
// Cholesky's factorization, its solves and the Krylov solves allocate
// nothing, once the arrays have grown to the pattern's size.
struct ShiftedLinearSolver::Sparse {
  using Matrix = Eigen::SparseMatrix<double>;
  // Not copied: M_rows refers to loop, and the multigrid to M_rows
  Sparse() = default;
  Sparse(const Sparse&) = delete;
  Sparse& operator=(const Sparse&) = delete;
  SparseMatrixCsr J;
  double c = 0.0;
  std::size_t half = 0;    // m of y = [x; v] when M is the velocity system, else 0
  Eigen::Index block = 1;  // the system's position_block_size()
  std::vector<Eigen::Triplet<double>> triplets;
  Matrix M;
  // J's pattern at the last factorization, compared once a factorization
  // (springs do not change between steps; contacts do)
  std::vector<std::size_t> pattern_rows, pattern_columns;
  std::size_t pattern_half = 0;
  // For that pattern: where each entry of J and each diagonal entry go in
  // M's values (a Jacobian of the same pattern is assembled by values
  // alone), and the analyses
  std::vector<Eigen::Index> slot, diagonal_slot;  // slot[k] = -1: entry k is not in M
  bool lu_analyzed = false, cholesky_analyzed = false, mirror_ready = false;
  // The slot of entry (j, i) for each slot of (i, j), -1 where M has none:
  // M is symmetric when every pair of mirrored values agrees
  std::vector<Eigen::Index> mirror;
  // M by rows for the Krylov solvers and the multigrid, whose products run
  // on the system's threads
  SystemRowLoop loop;
  SparseRows M_rows;
  bool rows_have_pattern = false;  // M_rows was built for M's present pattern
  Eigen::SparseLU<Matrix, Eigen::COLAMDOrdering<int>> lu;
  // Cholesky by the particles' 2 x 2 or 3 x 3 blocks (block_cholesky.hpp),
  // by scalars where the system's blocks are of another size
  BlockCholesky cholesky;
  JacobiPreconditioner jacobi;
  AlgebraicMultigrid multigrid;
  Bicgstab krylov;
  ConjugateGradient cg;
  // The last assembly gave a symmetric definite M (the definite form's
  // velocity system with equal masses): Cholesky, or CG, solve it
  bool symmetric = false;
  Eigen::VectorXd r, z;  // M z = r
  // lu_factorizations counts the direct ones, Cholesky's among them;
  // krylov_setups the preconditioners set up, cg_setups those for CG
  std::uint64_t krylov_iterations = 0, lu_fallbacks = 0, lu_factorizations = 0,
                cholesky_factorizations = 0, krylov_setups = 0, cg_setups = 0;
};

ShiftedLinearSolver::ShiftedLinearSolver() = default;
ShiftedLinearSolver::~ShiftedLinearSolver() = default;
ShiftedLinearSolver::ShiftedLinearSolver(ShiftedLinearSolver&&) noexcept = default;
ShiftedLinearSolver& ShiftedLinearSolver::operator=(ShiftedLinearSolver&&) noexcept = default;

void ShiftedLinearSolver::prepare(const OdeSystem& system, const SolveOptions& options) {
  const std::size_t n = system.dimension();
  const std::string jacobian = setting(options, "jacobian").value_or("exact");
  if (jacobian != "exact" && jacobian != "definite")
    throw UsageError("jacobian must be exact or definite, not '" + jacobian + "'");
  definite_ = jacobian == "definite";
  const std::string choice = setting(options, "linear_solver").value_or("");
  if (choice.empty()) {
    kind_ = !system.has_sparse_jacobian() || n <= dense_limit            ? Kind::dense
            : n <= (definite_ ? sparse_definite_limit : sparse_lu_limit) ? Kind::sparse
                                                                         : Kind::iterative;
  } else if (choice == "dense") {
    kind_ = Kind::dense;
  } else if (choice == "sparse" || choice == "iterative") {
    if (!system.has_sparse_jacobian())
      throw UsageError("linear_solver = " + choice + " needs a sparse Jacobian, and " +
                       system.name() + " has none");
    kind_ = choice == "sparse" ? Kind::sparse : Kind::iterative;
  } else {
    throw UsageError("linear_solver must be dense, sparse or iterative, not '" + choice + "'");
  }
  // J, the shifted matrix and its LU
  if (kind_ == Kind::dense)
    check_dense_memory(
        "the dense linear solver of this implicit method", options, n, 3.0,
        "use the setting linear_solver=sparse or iterative (with a sparse Jacobian)");
  const std::string preconditioner = setting(options, "preconditioner").value_or("");
  if (preconditioner.empty() || preconditioner == "multigrid") {
    preconditioner_ = PreconditionerKind::multigrid;
  } else if (preconditioner == "jacobi") {
    preconditioner_ = PreconditionerKind::jacobi;
  } else {
    throw UsageError("preconditioner must be multigrid or jacobi, not '" + preconditioner + "'");
  }
  krylov_tolerance_ = positive_setting(options, "linear_rtol", 1e-12, 1.0);
  if (definite_ && !system.has_definite_jacobian())
    throw UsageError(
        "jacobian = definite needs a system with a definite form of its Jacobian "
        "(a particle scene), and " +
        system.name() + " has none");
  factorizations_ = solves_ = 0;
  if (kind_ == Kind::dense) {
    sparse_.reset();
    dense_ = std::make_unique<Dense>();
    dense_->J.assign(n * n, 0.0);
    dense_->A.resize(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(n));
    dense_->lu = Eigen::PartialPivLU<Eigen::MatrixXd>(static_cast<Eigen::Index>(n));
    dense_->x.resize(static_cast<Eigen::Index>(n));
    return;
  }
  dense_.reset();
  sparse_ = std::make_unique<Sparse>();
  sparse_->block =
      static_cast<Eigen::Index>(std::max<std::size_t>(system.position_block_size(), 1));
  lu_factorizations_left_ = 0;
  lu_stretch_ = lu_after_fallback;
  factored_ = Factored::none;
}

void ShiftedLinearSolver::fall_back() {
  ++sparse_->lu_fallbacks;
  lu_factorizations_left_ = lu_stretch_;
  lu_stretch_ = std::min(2 * lu_stretch_, lu_after_fallback_limit);
}

namespace {

// y = [x; v] with x' = v exactly: the first m rows of J are [0, I] (stored
// zeros allowed)
bool is_second_order(const SparseMatrixCsr& J, std::size_t m) {
  if (m == 0 || J.rows != 2 * m) return false;
  for (std::size_t r = 0; r < m; ++r) {
    bool unit = false;
    for (std::size_t k = J.row_start[r]; k < J.row_start[r + 1]; ++k) {
      if (J.column[k] == m + r && J.value[k] == 1.0)
        unit = true;
      else if (J.value[k] != 0.0)
        return false;
    }
    if (!unit) return false;
  }
  return true;
}

}  // namespace

void ShiftedLinearSolver::factor(const OdeSystem& system, double t, std::span<const double> y,
                                 double c) {
  const auto n = static_cast<Eigen::Index>(system.dimension());
  ++factorizations_;
  if (kind_ == Kind::dense) {
    Dense& d = *dense_;
    if (definite_) {
      // The definite form comes sparse only: scatter it
      system.definite_sparse_jacobian(t, y, d.W);
      std::fill(d.J.begin(), d.J.end(), 0.0);
      for (std::size_t r = 0; r < d.W.rows; ++r)
        for (std::size_t k = d.W.row_start[r]; k < d.W.row_start[r + 1]; ++k)
          d.J[r * static_cast<std::size_t>(n) + d.W.column[k]] += d.W.value[k];
    } else {
      system.jacobian(t, y, d.J);
    }
    // A = I - c J
    const Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>
        J(d.J.data(), n, n);
    d.A.noalias() = -c * J;
    d.A.diagonal().array() += 1.0;
    d.lu.compute(d.A);
    if (!(std::abs(d.lu.determinant()) > 0.0) || !d.lu.matrixLU().allFinite())
      throw StepFailure("the Newton matrix I - c J is singular or not finite");
    return;
  }
  Sparse& s = *sparse_;
  if (definite_)
    system.definite_sparse_jacobian(t, y, s.J);
  else
    system.sparse_jacobian(t, y, s.J);
  s.c = c;
  s.half = is_second_order(s.J, system.second_order_size()) ? system.second_order_size() : 0;
  factored_ = Factored::none;
  const bool pattern_kept = same_pattern();
  assemble(c, pattern_kept);
  if (!pattern_kept) {
    remember_pattern();
    s.rows_have_pattern = false;
  }
  check_symmetry();
  if (kind_ == Kind::iterative) {
    if (lu_factorizations_left_ > 0) {
      --lu_factorizations_left_;
    } else {
      s.loop.system = &system;
      // M's values alone while its pattern is the one M_rows was built for
      if (!(s.rows_have_pattern && s.M_rows.assign_values(s.M))) {
        s.M_rows.assign(s.M, s.loop, s.block);
        s.rows_have_pattern = true;
      }
      if (preconditioner_ == PreconditionerKind::multigrid
              ? s.multigrid.setup(s.M, s.M_rows, s.block)
              : s.jacobi.setup(s.M)) {
        factored_ = Factored::krylov;
        ++s.krylov_setups;
        if (s.symmetric) ++s.cg_setups;
        return;
      }
      // a zero diagonal entry or a singular coarse matrix
      fall_back();
    }
  }
  factor_sparse_lu();
}

void ShiftedLinearSolver::assemble(double c, bool same_pattern) {
  Sparse& s = *sparse_;
  const std::size_t m = s.half, size = m > 0 ? m : s.J.rows;
  // M's entry of J's entry k in row r: -c J (A), or for S the last m rows, -c^2 on
  // the position columns and -c on the velocity ones
  const auto weight = [&](std::size_t column) { return m > 0 && column < m ? -c * c : -c; };
  const std::size_t first_row = m > 0 ? m : 0;
  if (same_pattern) {
    double* values = s.M.valuePtr();
    std::fill(values, values + s.M.nonZeros(), 0.0);
    for (const Eigen::Index d : s.diagonal_slot) values[d] = 1.0;
    for (std::size_t r = first_row; r < s.J.rows; ++r)
      for (std::size_t k = s.J.row_start[r]; k < s.J.row_start[r + 1]; ++k)
        values[s.slot[k]] += weight(s.J.column[k]) * s.J.value[k];
    return;
  }
  s.triplets.clear();
  s.triplets.reserve(s.J.nonzeros() + size);
  for (std::size_t i = 0; i < size; ++i)
    s.triplets.emplace_back(static_cast<int>(i), static_cast<int>(i), 1.0);
  if (m > 0) {
    // S = I - c Av - c^2 Ax from the last m rows of J = [[0, I], [Ax, Av]]
    for (std::size_t r = m; r < 2 * m; ++r)
      for (std::size_t k = s.J.row_start[r]; k < s.J.row_start[r + 1]; ++k) {
        const std::size_t j = s.J.column[k];
        const bool position = j < m;
        s.triplets.emplace_back(static_cast<int>(r - m), static_cast<int>(position ? j : j - m),
                                (position ? -c * c : -c) * s.J.value[k]);
      }
  } else {
    // A = I - c J
    for (std::size_t r = 0; r < s.J.rows; ++r)
      for (std::size_t k = s.J.row_start[r]; k < s.J.row_start[r + 1]; ++k)
        s.triplets.emplace_back(static_cast<int>(r), static_cast<int>(s.J.column[k]),
                                -c * s.J.value[k]);
  }
  s.M.resize(static_cast<Eigen::Index>(size), static_cast<Eigen::Index>(size));
  s.M.setFromTriplets(s.triplets.begin(), s.triplets.end());
  s.M.makeCompressed();
  s.r.resize(static_cast<Eigen::Index>(size));
  s.z.resize(static_cast<Eigen::Index>(size));
  // The slots of this pattern, for the next assemblies
  const auto slot_of = [&](Eigen::Index row, Eigen::Index column) {
    const int* begin = s.M.innerIndexPtr() + s.M.outerIndexPtr()[column];
    const int* end = s.M.innerIndexPtr() + s.M.outerIndexPtr()[column + 1];
    return static_cast<Eigen::Index>(std::lower_bound(begin, end, static_cast<int>(row)) -
                                     s.M.innerIndexPtr());
  };
  s.slot.assign(s.J.nonzeros(), -1);
  for (std::size_t r = first_row; r < s.J.rows; ++r)
    for (std::size_t k = s.J.row_start[r]; k < s.J.row_start[r + 1]; ++k) {
      const std::size_t j = s.J.column[k];
      s.slot[k] = slot_of(static_cast<Eigen::Index>(r - first_row),
                          static_cast<Eigen::Index>(m > 0 && j >= m ? j - m : j));
    }
  s.diagonal_slot.resize(size);
  for (std::size_t i = 0; i < size; ++i)
    s.diagonal_slot[i] = slot_of(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(i));
}

namespace {

// For each stored entry (i, j) of the column-major M, the slot of (j, i) (-1: none)
std::vector<Eigen::Index> mirror_slots(const Eigen::SparseMatrix<double>& M) {
  std::vector<Eigen::Index> mirror(static_cast<std::size_t>(M.nonZeros()), -1);
  const int* start = M.outerIndexPtr();
  const int* row = M.innerIndexPtr();
  for (Eigen::Index j = 0; j < M.outerSize(); ++j)
    for (int k = start[j]; k < start[j + 1]; ++k) {
      const int* begin = row + start[row[k]];
      const int* end = row + start[row[k] + 1];
      const int* at = std::lower_bound(begin, end, static_cast<int>(j));
      if (at != end && *at == j) mirror[static_cast<std::size_t>(k)] = at - row;
    }
  return mirror;
}

// Symmetric to round-off: |m_ij - m_ji| <= 1e-13 max |m| for every stored
// pair (sums of several springs' terms in different orders differ in the
// last bits, and where they cancel, relative to the largest entry)
bool is_symmetric(const Eigen::SparseMatrix<double>& M, const std::vector<Eigen::Index>& mirror) {
  const double* value = M.valuePtr();
  double largest = 0.0;
  for (std::size_t k = 0; k < mirror.size(); ++k) largest = std::max(largest, std::abs(value[k]));
  const double tolerance = 1e-13 * largest;
  for (std::size_t k = 0; k < mirror.size(); ++k) {
    const double mirrored = mirror[k] < 0 ? 0.0 : value[mirror[k]];
    if (!(std::abs(value[k] - mirrored) <= tolerance)) return false;
  }
  return true;
}

}  // namespace

// J's pattern against the last assembly's: the slots and the analyses
// (orderings, the mirror slots) hold for the pattern they were made for, and
// are forgotten when it changed (contacts).  It is recorded only once M and
// its slots are assembled for it, so a failed assembly is not taken for one.
bool ShiftedLinearSolver::same_pattern() const {
  const Sparse& s = *sparse_;
  return s.J.row_start == s.pattern_rows && s.J.column == s.pattern_columns &&
         s.half == s.pattern_half;
}

void ShiftedLinearSolver::remember_pattern() {
  Sparse& s = *sparse_;
  s.pattern_rows = s.J.row_start;
  s.pattern_columns = s.J.column;
  s.pattern_half = s.half;
  s.lu_analyzed = s.cholesky_analyzed = s.mirror_ready = false;
}

// Is M symmetric?  The definite form's velocity system is symmetric positive
// definite when the masses are equal (M S = M - c C - c^2 K is for any
// masses), and then Cholesky, or CG with the multigrid, solves it.
void ShiftedLinearSolver::check_symmetry() {
  Sparse& s = *sparse_;
  s.symmetric = false;
  if (!definite_ || s.half == 0) return;
  if (!s.mirror_ready) {
    s.mirror = mirror_slots(s.M);
    s.mirror_ready = true;
  }
  s.symmetric = is_symmetric(s.M, s.mirror);
}

void ShiftedLinearSolver::factor_sparse_lu() {
  Sparse& s = *sparse_;
  // Cholesky's factor costs a sixth of the LU on the stiff cloth (lower
  // triangle only, no pivoting, by blocks)
  if (s.symmetric) {
    if (!s.cholesky_analyzed) {
      s.cholesky.analyze(s.M, s.block == 2 || s.block == 3 ? static_cast<int>(s.block) : 1);
      s.cholesky_analyzed = true;
    }
    if (s.cholesky.analyzed() && s.cholesky.factorize(s.M)) {
      ++s.lu_factorizations;
      ++s.cholesky_factorizations;
      factored_ = Factored::cholesky;
      return;
    }
  }
  if (!s.lu_analyzed) {
    s.lu.analyzePattern(s.M);
    s.lu_analyzed = true;
  }
  s.lu.factorize(s.M);
  if (s.lu.info() != Eigen::Success)
    throw StepFailure(std::string("the sparse LU of ") +
                      (s.half > 0 ? "the velocity system" : "I - c J") +
                      " failed: " + s.lu.lastErrorMessage());
  ++s.lu_factorizations;
  factored_ = Factored::lu;
}

std::uint64_t ShiftedLinearSolver::krylov_iterations() const {
  return sparse_ ? sparse_->krylov_iterations : 0;
}

std::uint64_t ShiftedLinearSolver::lu_fallbacks() const {
  return sparse_ ? sparse_->lu_fallbacks : 0;
}

// "LU", "Cholesky", or "Cholesky and LU": which the direct factorizations were
std::string ShiftedLinearSolver::direct_factorizations() const {
  if (!sparse_ || sparse_->cholesky_factorizations == 0) return "LU";
  return sparse_->cholesky_factorizations == sparse_->lu_factorizations ? "Cholesky"
                                                                        : "Cholesky and LU";
}

std::string ShiftedLinearSolver::description() const {
  const char* velocity = sparse_ && sparse_->half > 0 ? ", velocity system" : "";
  const std::string source = definite_ ? "analytic, definite form" : "analytic";
  switch (kind_) {
    case Kind::dense:
      return source + " (dense LU)";
    case Kind::sparse:
      return source + " (sparse " + direct_factorizations() + velocity + ")";
    case Kind::iterative:
      break;
  }
  const std::uint64_t cg = sparse_ ? sparse_->cg_setups : 0,
                      krylov = sparse_ ? sparse_->krylov_setups : 0;
  std::string text = source + (cg == 0        ? " (BiCGSTAB, "
                               : cg == krylov ? " (CG, "
                                              : " (CG and BiCGSTAB, ");
  text += preconditioner_ == PreconditionerKind::multigrid ? "multigrid" : "Jacobi";
  text += velocity;
  text += ": ";
  text += std::to_string(krylov_iterations()) + " iterations";
  if (lu_fallbacks() > 0)
    text += "; sparse " + direct_factorizations() + " for " +
            std::to_string(sparse_->lu_factorizations) + " of " + std::to_string(factorizations_) +
            " factorizations after " + std::to_string(lu_fallbacks()) +
            (lu_fallbacks() == 1 ? " fallback" : " fallbacks");
  return text + ")";
}

void ShiftedLinearSolver::solve(std::span<const double> b, std::span<double> x) {
  solve(b, x, krylov_tolerance_);
}

void ShiftedLinearSolver::solve(std::span<const double> b, std::span<double> x, double forcing) {
  const auto n = static_cast<Eigen::Index>(b.size());
  ++solves_;
  const Eigen::Map<const Eigen::VectorXd> rhs(b.data(), n);
  Eigen::Map<Eigen::VectorXd> out(x.data(), n);
  if (kind_ == Kind::dense) {
    dense_->x.noalias() = dense_->lu.solve(rhs);
    out = dense_->x;
    return;
  }
  if (factored_ == Factored::none)
    throw StepFailure("the linear solver was asked to solve before a factorization succeeded");
  Sparse& s = *sparse_;
  const auto m = static_cast<Eigen::Index>(s.half);
  // The right-hand side of M z = r (before x is written: b and x may alias)
  if (m > 0) {
    // r = b2 + c Ax b1
    s.r = rhs.tail(m);
    for (std::size_t row = s.half; row < 2 * s.half; ++row)
      for (std::size_t k = s.J.row_start[row]; k < s.J.row_start[row + 1]; ++k)
        if (s.J.column[k] < s.half)
          s.r[static_cast<Eigen::Index>(row - s.half)] += s.c * s.J.value[k] * b[s.J.column[k]];
  } else {
    s.r = rhs;
  }
  if (factored_ == Factored::krylov) {
    const Preconditioner& K = preconditioner_ == PreconditionerKind::multigrid
                                  ? static_cast<const Preconditioner&>(s.multigrid)
                                  : s.jacobi;
    // A CG iteration costs half a BiCGSTAB one: twice the iterations, the same work
    const int budget =
        (preconditioner_ == PreconditionerKind::multigrid ? multigrid_budget : jacobi_budget) *
        (s.symmetric ? 2 : 1);
    const KrylovOutcome outcome = s.symmetric
                                      ? s.cg.solve(s.M_rows, K, s.r, s.z, forcing, budget)
                                      : s.krylov.solve(s.M_rows, K, s.r, s.z, forcing, budget);
    s.krylov_iterations += static_cast<std::uint64_t>(outcome.iterations);
    if (outcome.converged) {
      lu_stretch_ = lu_after_fallback;
    } else {
      fall_back();
      factor_sparse_lu();
    }
  }
  if (factored_ == Factored::lu) s.z = s.lu.solve(s.r);
  if (factored_ == Factored::cholesky) s.cholesky.solve(s.r, s.z);
  if (m > 0) {
    // dx = b1 + c dv
    out.head(m) = rhs.head(m) + s.c * s.z;
    out.tail(m) = s.z;
  } else {
    out = s.z;
  }
}

}  // namespace stepwise
