#pragma once
// The linear algebra of the implicit methods: factor A = I - c J once per
// Jacobian, J = df/dy at (t, y), then solve A x = b for as many b as needed.
//   dense:     Eigen's partial-pivoting LU, for small systems;
//   sparse:    Eigen's SparseLU on the system's sparse Jacobian;
//   iterative: BiCGSTAB (CG where M is symmetric, below) to a relative
//              residual |M z - r| <= 1e-12 |r| of the system M z = r it
//              solves (setting "linear_rtol"; Newton's solves stop at 1e-3
//              unless it is set, implicit_stage.hpp).
// Chosen by size for a system with a sparse Jacobian (dense up to 64 states,
// sparse up to 1000, iterative above; with jacobian = definite sparse up to
// 50000) unless the settings say linear_solver = dense | sparse | iterative.
// In stiff_scale_benchmark (one run, one thread; the 11 x 11 cloth in a
// run with that size added) BiCGSTAB with the multigrid and the LU take
// about as long a step on the 11 x 11 cloth (714 states), and from the
// 16 x 16 one (1524) on the multigrid is ahead, for both methods (1.5x
// there, 3.6x at 64 x 64); below about 600 states the multigrid's coarsest
// level is the whole velocity system, factored dense.  On the definite form
// Cholesky leads CG with the multigrid up to the 64 x 64 cloth (24564
// states: 22 against 24 ms a step) and trails at 128 x 128 (187 against
// 114 ms).
//
// With the setting jacobian = definite, J is the system's definite form W
// (OdeSystem::definite_sparse_jacobian): the velocity system stays positive
// definite where compressed springs make J's indefinite, and where it is
// also symmetric (equal masses) the sparse kind factors it by Cholesky
// instead of the LU, by the particles' 2 x 2 or 3 x 3 blocks
// (block_cholesky.hpp; by scalars for a system of other blocks).
//
// On a second-order system y = [x; v], f = [v; a(t, x, v)] both sparse kinds
// solve the velocity system of Baraff & Witkin ("Large Steps in Cloth
// Simulation", SIGGRAPH 1998, section 3) instead of A: with J = [[0, I], [Ax, Av]],
//   A [dx; dv] = [b1; b2]   <=>   S dv = b2 + c Ax b1,  dx = b1 + c dv,
//   S = I - c Av - c^2 Ax   (half the size; M S = M - c C - c^2 K for masses M).
// While the springs are stretched, S's eigenvalues 1 + c^2 w^2 (undamped
// modes w) are real and >= 1, where those of A, 1 -+ i c w, spread along a
// line that BiCGSTAB crosses badly.  Its preconditioner is the
// smoothed-aggregation multigrid of algebraic_multigrid.hpp (setting
// preconditioner = multigrid, the default, or jacobi), which keeps the
// iteration count nearly flat as scenes grow.  Compressed springs make S
// indefinite (transverse stiffness k (1 - l/L) < 0), and there BiCGSTAB may
// need many more iterations: a solve that has not converged after 100 (with
// Jacobi: 500; CG twice as many, each half the work) falls back to the
// sparse LU (or Cholesky, as above) of the same system, which the next 8
// factorizations keep before the Krylov solver is tried again (16, 32, ...
// up to 512 while no Krylov solve converges between two fallbacks).  The definite
// form's velocity system (setting jacobian = definite), where it is symmetric
// (equal masses), is symmetric positive definite: the sparse kind factors it
// by Cholesky, and the iterative kind solves it by CG (conjugate_gradient.hpp)
// with the same multigrid, whose V-cycle is symmetric (R = P^T, as many
// block-Jacobi sweeps after as before, each symmetric block's inverse made
// symmetric).  The Krylov solvers' and the V-cycle's matrix products run by
// rows on the system's threads (OdeSystem::for_each_range, sparse_rows.hpp),
// each row summed in one thread's order: any thread count gives the same bits.

#include <memory>
#include <span>
#include <string>

#include "integrators/integrator.hpp"

namespace stepwise {

class ShiftedLinearSolver {
 public:
  enum class Kind { dense, sparse, iterative };
  enum class PreconditionerKind { multigrid, jacobi };

  ShiftedLinearSolver();
  ~ShiftedLinearSolver();
  ShiftedLinearSolver(ShiftedLinearSolver&&) noexcept;
  ShiftedLinearSolver& operator=(ShiftedLinearSolver&&) noexcept;

  // By default a system with a sparse Jacobian is solved densely up to 64
  // states, by the sparse kind up to 1000 (the definite form: 50000) and
  // iteratively above.
  static constexpr std::size_t dense_limit = 64, sparse_lu_limit = 1000,
                               sparse_definite_limit = 50000;

  // Choose the kind (settings "linear_solver", "preconditioner",
  // "linear_rtol", else by size) and the Jacobian's form (setting "jacobian"
  // = exact | definite), and size the buffers; throws UsageError for an
  // impossible choice.
  void prepare(const OdeSystem& system, const SolveOptions& options);

  // Evaluate J at (t, y) and factor I - c J.  Throws StepFailure if singular.
  void factor(const OdeSystem& system, double t, std::span<const double> y, double c);
  // x = (I - c J)^{-1} b with the last factorization; x and b may alias.
  void solve(std::span<const double> b, std::span<double> x);
  // The same, but a Krylov solve stops at the relative residual `forcing`
  // instead of linear_rtol: an inexact Newton step, whose error Newton's
  // next iteration corrects.  The direct kinds solve exactly.
  void solve(std::span<const double> b, std::span<double> x, double forcing);

  Kind kind() const { return kind_; }
  std::uint64_t factorizations() const { return factorizations_; }
  std::uint64_t solves() const { return solves_; }
  std::uint64_t krylov_iterations() const;
  std::uint64_t lu_fallbacks() const;
  // "analytic (BiCGSTAB, multigrid, velocity system: 812 iterations)" and the
  // like ("CG" where the definite form's system was symmetric)
  std::string description() const;

  // Iterations before the LU takes over: a multigrid iteration costs about
  // five Jacobi ones
  static constexpr int multigrid_budget = 100, jacobi_budget = 500;
  // Factorizations that keep the LU after a fallback: 8, doubled (up to
  // 512) for each fallback with no converged Krylov solve since the last
  // (a run of systems the iterations cannot solve, as backward Euler's
  // Newton systems of a cloth at k = 5e7), back to 8 after one converges
  static constexpr int lu_after_fallback = 8, lu_after_fallback_limit = 512;

 private:
  struct Dense;
  struct Sparse;
  // Whether J has the pattern of the last assembly; remember_pattern()
  // records J's once M is assembled for it
  bool same_pattern() const;
  void remember_pattern();
  // M from J, by values alone on the same pattern
  void assemble(double c, bool same_pattern);
  void check_symmetry();
  void factor_sparse_lu();
  std::string direct_factorizations() const;
  Kind kind_ = Kind::dense;
  PreconditionerKind preconditioner_ = PreconditionerKind::multigrid;
  bool definite_ = false;  // setting jacobian = definite: the system's definite form of J
  double krylov_tolerance_ = 1e-12;
  std::unique_ptr<Dense> dense_;
  std::unique_ptr<Sparse> sparse_;
  std::uint64_t factorizations_ = 0, solves_ = 0;
  // What the last sparse factorization left ready: the Krylov solver's
  // preconditioner, the LU, the Cholesky factor, or nothing (it failed)
  enum class Factored { none, krylov, lu, cholesky };
  Factored factored_ = Factored::none;
  int lu_factorizations_left_ = 0;  // after a fallback, before the Krylov solver again
  int lu_stretch_ = lu_after_fallback;  // of the next fallback's
  void fall_back();                     // to the LU, for lu_stretch_ factorizations
};

}  // namespace stepwise
