#include "integrators/linear/algebraic_multigrid.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <cstring>
#include <vector>

#include "integrators/linear/bicgstab.hpp"
#include "integrators/linear/conjugate_gradient.hpp"
#include "laplacian.hpp"

using namespace stepwise;
using Matrix = AlgebraicMultigrid::Matrix;
using stepwise::testing::laplacian;
using stepwise::testing::laplacian_in_blocks;

namespace {

// Average residual reduction per V-cycle of x <- x + V(b - A x) over 10 cycles
double contraction(const Matrix& A, const AlgebraicMultigrid& multigrid) {
  const Eigen::VectorXd b = Eigen::VectorXd::Ones(A.rows());
  Eigen::VectorXd x = Eigen::VectorXd::Zero(A.rows()), correction(A.rows());
  const double start = b.norm();
  for (int cycle = 0; cycle < 10; ++cycle) {
    multigrid.apply(b - A * x, correction);
    x += correction;
  }
  return std::pow((b - A * x).norm() / start, 1.0 / 10.0);
}

// L (x) I_2 plus the given entries: two copies of L interleaved as 2-blocks
// (u_0, w_0, u_1, w_1, ...)
Matrix two_copies(const Matrix& L, std::vector<Eigen::Triplet<double>> entries = {}) {
  for (Eigen::Index j = 0; j < L.outerSize(); ++j)
    for (Matrix::InnerIterator it(L, j); it; ++it)
      for (int component = 0; component < 2; ++component)
        entries.emplace_back(static_cast<int>(2 * it.row() + component),
                             static_cast<int>(2 * j + component), it.value());
  Matrix A(2 * L.rows(), 2 * L.cols());
  A.setFromTriplets(entries.begin(), entries.end());
  return A;
}

// |(u, V w) - (V u, w)| / (|u| |w|) for two fixed vectors: 0 for a symmetric V
double asymmetry(const AlgebraicMultigrid& V, Eigen::Index n) {
  const Eigen::VectorXd u = Eigen::VectorXd::LinSpaced(n, -1.0, 2.0).array().sin();
  const Eigen::VectorXd w = Eigen::VectorXd::LinSpaced(n, 0.0, 7.0).array().cos();
  Eigen::VectorXd Vu, Vw;
  V.apply(u, Vu);
  V.apply(w, Vw);
  return std::abs(u.dot(Vw) - Vu.dot(w)) / (u.norm() * w.norm());
}

}  // namespace

TEST_CASE("a multigrid V-cycle contracts the error by less than half at every grid size",
          "[numeric][linear][multigrid]") {
  for (const int N : {32, 64, 128}) {
    const Matrix A = laplacian(N);
    const SparseRows A_rows(A);
    AlgebraicMultigrid multigrid;
    REQUIRE(multigrid.setup(A, A_rows));
    INFO("N = " << N << ", levels " << multigrid.levels() << ", operator complexity "
                << multigrid.operator_complexity());
    CHECK(multigrid.levels() >= 2);
    // Aggregation coarsens ~9x per level: the hierarchy costs < 1.5x the fine matrix
    CHECK(multigrid.operator_complexity() < 1.5);
    // Smoothed aggregation on the Laplacian: about 0.3 per cycle; a
    // two-level method without coarse correction would tend to 1 - O(1/N^2)
    CHECK(contraction(A, multigrid) < 0.5);
  }
}

TEST_CASE("BiCGSTAB's iterations stay flat with the multigrid and grow with N under Jacobi",
          "[numeric][linear][multigrid]") {
  std::vector<int> multigrid_iterations, jacobi_iterations;
  Bicgstab krylov;
  for (const int N : {32, 128}) {
    const Matrix A = laplacian(N);
    const SparseRows A_rows(A);
    const Eigen::VectorXd b = Eigen::VectorXd::Ones(A.rows());
    AlgebraicMultigrid multigrid;
    JacobiPreconditioner jacobi;
    REQUIRE(multigrid.setup(A, A_rows));
    REQUIRE(jacobi.setup(A));
    for (const Preconditioner* K : {static_cast<const Preconditioner*>(&multigrid),
                                    static_cast<const Preconditioner*>(&jacobi)}) {
      Eigen::VectorXd x;
      const Bicgstab::Outcome outcome = krylov.solve(A_rows, *K, b, x, 1e-10, 1000);
      REQUIRE(outcome.converged);
      // The reported residual is the true one
      CHECK((A * x - b).norm() <= 1e-10 * b.norm());
      CHECK_THAT(outcome.relative_residual,
                 Catch::Matchers::WithinRel((A * x - b).norm() / b.norm(), 1e-6));
      (K == &multigrid ? multigrid_iterations : jacobi_iterations).push_back(outcome.iterations);
    }
  }
  INFO("multigrid " << multigrid_iterations[0] << " -> " << multigrid_iterations[1] << ", Jacobi "
                    << jacobi_iterations[0] << " -> " << jacobi_iterations[1]);
  // 16x the unknowns: Jacobi's count follows sqrt(cond) ~ N (4x), the multigrid's hardly moves
  CHECK(jacobi_iterations[1] >= 3 * jacobi_iterations[0]);
  CHECK(multigrid_iterations[1] <= multigrid_iterations[0] + 3);
  CHECK(multigrid_iterations[1] <= 15);
}

TEST_CASE("the multigrid V-cycle is symmetric, and CG with it solves the Laplacian in flat counts",
          "[numeric][linear][multigrid]") {
  // CG needs a symmetric positive definite preconditioner: with R = P^T, an
  // exact coarsest solve and as many (block) Jacobi sweeps after the coarse
  // correction as before, the V-cycle V is symmetric, (u, V w) = (V u, w) to
  // round-off (|V| ~ 1 on the Laplacian, so 1e-12 of |u| |w| is far above
  // the sums' error and far below any asymmetry of the cycle's parts)
  std::vector<int> multigrid_iterations, jacobi_iterations;
  ConjugateGradient cg;
  for (const int N : {32, 128}) {
    const Matrix A = laplacian(N);
    const SparseRows A_rows(A);
    AlgebraicMultigrid multigrid;
    JacobiPreconditioner jacobi;
    REQUIRE(multigrid.setup(A, A_rows));
    REQUIRE(jacobi.setup(A));
    CHECK(asymmetry(multigrid, A.rows()) <= 1e-12);
    const Eigen::VectorXd u = Eigen::VectorXd::LinSpaced(A.rows(), -1.0, 2.0).array().sin();
    Eigen::VectorXd Vu;
    multigrid.apply(u, Vu);
    CHECK(u.dot(Vu) > 0.0);
    const Eigen::VectorXd b = Eigen::VectorXd::Ones(A.rows());
    for (const Preconditioner* K : {static_cast<const Preconditioner*>(&multigrid),
                                    static_cast<const Preconditioner*>(&jacobi)}) {
      Eigen::VectorXd x;
      const ConjugateGradient::Outcome outcome = cg.solve(A_rows, *K, b, x, 1e-10, 1000);
      REQUIRE(outcome.converged);
      CHECK((A * x - b).norm() <= 1e-10 * b.norm());
      (K == &multigrid ? multigrid_iterations : jacobi_iterations).push_back(outcome.iterations);
    }
  }
  INFO("multigrid " << multigrid_iterations[0] << " -> " << multigrid_iterations[1] << ", Jacobi "
                    << jacobi_iterations[0] << " -> " << jacobi_iterations[1]);
  // As for BiCGSTAB above: Jacobi's count follows sqrt(cond) ~ N, the multigrid's hardly moves
  CHECK(jacobi_iterations[1] >= 3 * jacobi_iterations[0]);
  CHECK(multigrid_iterations[1] <= multigrid_iterations[0] + 5);
}

TEST_CASE("CG stops, not converged, where the matrix is not definite", "[numeric][linear]") {
  // A = -diag(1, 2, 3), b = 1: the first curvature (p, A p) = -6 < 0, so
  // A is not positive definite and CG's step would climb, not descend
  Matrix A(3, 3);
  for (int i = 0; i < 3; ++i) A.insert(i, i) = -(i + 1.0);
  Matrix I(3, 3);
  I.setIdentity();
  JacobiPreconditioner identity;
  REQUIRE(identity.setup(I));
  ConjugateGradient cg;
  Eigen::VectorXd x;
  const ConjugateGradient::Outcome outcome =
      cg.solve(SparseRows(A), identity, Eigen::Vector3d::Ones(), x, 1e-12, 100);
  CHECK_FALSE(outcome.converged);
  CHECK(outcome.iterations == 1);
  CHECK(x == Eigen::Vector3d::Zero());
}

TEST_CASE("BiCGSTAB solves a nonsymmetric system and says when it stops short",
          "[numeric][linear]") {
  // Convection-diffusion -u'' + 20 u' by central differences at spacing
  // h = 1/200 (times h^2: -(1 + 10h) u_{i-1} + 2 u_i - (1 - 10h) u_{i+1}),
  // 400 points: nonsymmetric, weakly diagonally dominant
  const int n = 400;
  std::vector<Eigen::Triplet<double>> entries;
  for (int i = 0; i < n; ++i) {
    entries.emplace_back(i, i, 2.0);
    if (i > 0) entries.emplace_back(i, i - 1, -1.0 - 0.05);
    if (i + 1 < n) entries.emplace_back(i, i + 1, -1.0 + 0.05);
  }
  Matrix A(n, n);
  A.setFromTriplets(entries.begin(), entries.end());
  const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(n, -1.0, 1.0);
  JacobiPreconditioner jacobi;
  REQUIRE(jacobi.setup(A));
  Bicgstab krylov;
  Eigen::VectorXd x;
  const SparseRows A_rows(A);
  const Bicgstab::Outcome solved = krylov.solve(A_rows, jacobi, b, x, 1e-12, 2000);
  CHECK(solved.converged);
  CHECK((A * x - b).norm() <= 1e-12 * b.norm());
  // Three iterations cannot get there: not converged, with the residual reached
  const Bicgstab::Outcome short_of = krylov.solve(A_rows, jacobi, b, x, 1e-12, 3);
  CHECK_FALSE(short_of.converged);
  CHECK(short_of.iterations == 3);
  CHECK(short_of.relative_residual > 1e-12);
}

TEST_CASE("blocks of unknowns are aggregated together", "[numeric][linear][multigrid]") {
  // Two uncoupled copies of the Laplacian interleaved as 2-blocks (u_0, w_0,
  // u_1, w_1, ...): aggregating by block keeps both components on every
  // coarse level, so the cycle contracts as well as on one Laplacian
  const Matrix A = two_copies(laplacian(48));
  const SparseRows A_rows(A);
  AlgebraicMultigrid multigrid;
  REQUIRE(multigrid.setup(A, A_rows, 2));
  CHECK(contraction(A, multigrid) < 0.5);
}

TEST_CASE("the multigrid refuses a matrix with a zero diagonal entry", "[linear][multigrid]") {
  Matrix A = laplacian(24);
  A.coeffRef(5, 5) = 0.0;
  const SparseRows A_rows(A);
  AlgebraicMultigrid multigrid;
  CHECK_FALSE(multigrid.setup(A, A_rows));
}

TEST_CASE("the smoother relaxes a block's strongly coupled components together",
          "[numeric][linear][multigrid]") {
  // A = L (x) I_2 + I (x) C, C = 100 [1, -0.99; -0.99, 1]: each node's two
  // components are coupled far more strongly than the nodes are (C's
  // eigenvalues 1 on (1, 1) and 199 on (1, -1), against L's 0 to 8).  Every
  // coupling between nodes is weak by the strength measure (|-I|_F = 1.4
  // against 0.08 |4 I + C|_F = 16), so coarsening stalls at once and the
  // cycle is the smoother alone: 10 sweeps.  Point Jacobi divides by the
  // diagonal 104 and damps the (1, 1) components of rough errors by only
  // 1 - omega 9 / 104 ~ 0.94 a sweep; block Jacobi divides by the block
  // 4 I + C, which holds the coupling (measured: 0.94 and 0.19 a cycle)
  const Matrix L = laplacian(48);
  std::vector<Eigen::Triplet<double>> coupling;
  for (int node = 0; node < L.rows(); ++node)
    for (int a = 0; a < 2; ++a)
      for (int c = 0; c < 2; ++c)
        coupling.emplace_back(2 * node + a, 2 * node + c, a == c ? 100.0 : -99.0);
  const Matrix A = two_copies(L, coupling);
  const SparseRows A_rows(A);
  AlgebraicMultigrid multigrid;
  REQUIRE(multigrid.setup(A, A_rows, 2));
  REQUIRE(multigrid.levels() == 1);  // the smoother's sweeps alone
  CHECK(contraction(A, multigrid) < 0.5);
  // The sweeps are symmetric with the blocks' inverses (CG's requirement)
  CHECK(asymmetry(multigrid, A.rows()) <= 1e-12);
}

TEST_CASE("the V-cycle by 3 x 3 blocks is symmetric and contracts",
          "[numeric][linear][multigrid]") {
  // The Laplacian times a full symmetric positive definite 3 x 3 block:
  // several levels, each smoothed by the blocks' inverses
  const Matrix A = laplacian_in_blocks(48);
  const SparseRows A_rows(A, one_thread(), 3);
  AlgebraicMultigrid multigrid;
  REQUIRE(multigrid.setup(A, A_rows, 3));
  INFO("levels " << multigrid.levels());
  REQUIRE(multigrid.levels() >= 2);
  CHECK(contraction(A, multigrid) < 0.5);
  CHECK(asymmetry(multigrid, A.rows()) <= 1e-12);
}

TEST_CASE("a multigrid set up again gives the bits of a new one", "[linear][multigrid]") {
  // The levels keep their arrays between setups: after a larger matrix, a
  // smaller one and a failed setup, the V-cycle of the first matrix again
  // is that of a multigrid that saw only it
  const Matrix large = laplacian_in_blocks(48), small = laplacian_in_blocks(20);
  Matrix broken = laplacian_in_blocks(30);
  broken.coeffRef(7, 7) = 0.0;
  const SparseRows large_rows(large, one_thread(), 3), small_rows(small, one_thread(), 3),
      broken_rows(broken, one_thread(), 3);
  AlgebraicMultigrid fresh, reused;
  REQUIRE(fresh.setup(large, large_rows, 3));
  REQUIRE(reused.setup(large, large_rows, 3));
  REQUIRE(reused.setup(small, small_rows, 3));
  CHECK_FALSE(reused.setup(broken, broken_rows, 3));
  REQUIRE(reused.setup(large, large_rows, 3));
  CHECK(reused.levels() == fresh.levels());
  const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(large.rows(), -1.0, 2.0).array().sin();
  Eigen::VectorXd expected, x;
  fresh.apply(b, expected);
  reused.apply(b, x);
  CHECK(std::memcmp(x.data(), expected.data(),
                    sizeof(double) * static_cast<std::size_t>(x.size())) == 0);
}

TEST_CASE("a singular diagonal block keeps its diagonal's inverse in the smoother",
          "[linear][multigrid]") {
  // Two Laplacian copies as 2-blocks, with a coupling 4 between the
  // components of every 97th node: there the diagonal block is [4 4; 4 4],
  // singular, while A is not (the coupling moves a few eigenvalues by +-4).
  // That block has no inverse (LU's would be undefined); the smoother takes
  // 1 / a_ii there, and the multigrid still preconditions BiCGSTAB to
  // convergence
  const Matrix L = laplacian(32);
  std::vector<Eigen::Triplet<double>> coupling;
  for (int node = 0; node < L.rows(); node += 97) {
    REQUIRE(L.coeff(node, node) == 4.0);
    coupling.emplace_back(2 * node, 2 * node + 1, 4.0);
    coupling.emplace_back(2 * node + 1, 2 * node, 4.0);
  }
  const Matrix A = two_copies(L, coupling);
  const SparseRows A_rows(A);
  AlgebraicMultigrid multigrid;
  REQUIRE(multigrid.setup(A, A_rows, 2));
  const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(A.rows(), -1.0, 1.0);
  Eigen::VectorXd x;
  multigrid.apply(b, x);
  CHECK(x.allFinite());
  Bicgstab krylov;
  const Bicgstab::Outcome outcome = krylov.solve(A_rows, multigrid, b, x, 1e-10, 1000);
  INFO("BiCGSTAB iterations " << outcome.iterations);
  CHECK(outcome.converged);
  CHECK((A * x - b).norm() <= 1e-10 * b.norm());
}
