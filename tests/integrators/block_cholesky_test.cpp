#include "integrators/linear/block_cholesky.hpp"

#include <Eigen/Dense>
#include <Eigen/SparseCholesky>
#include <catch2/catch.hpp>
#include <limits>
#include <random>
#include <vector>

using namespace stepwise;
using Matrix = BlockCholesky::Matrix;

namespace {

// A velocity system's shape on an N x N grid of particles in B dimensions:
// M = I + sum over grid links (i, j) of 100 G^T G on the link's rows and
// columns [i; j], G a random B x 2B matrix (entries in [-1, 1]).  Each link
// adds G_i^T G_j to block ij, not a symmetric block; M is symmetric positive
// definite with eigenvalues in [1, 1 + 6 * 100 * 2 B^2] (at most 6 links a
// particle, |G|_2^2 <= 2 B^2): cond(M) <= 1.1e4.  Every fifth link has a
// zero column in G_i: its block ij misses a row of entries.  Particle `lone`
// has no links: its block holds its B diagonal scalars alone.
Matrix grid_system(int N, int B, unsigned seed, int lone = -1) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  const int n = N * N * B;
  Eigen::MatrixXd dense = Eigen::MatrixXd::Identity(n, n);
  int links = 0;
  const auto link = [&](int i, int j) {
    if (i == lone || j == lone) return;
    Eigen::MatrixXd G = Eigen::MatrixXd::NullaryExpr(B, 2 * B, [&] { return uniform(random); });
    if (++links % 5 == 0) G.col(0).setZero();
    const Eigen::MatrixXd K = 100.0 * G.transpose() * G;
    const int at[2] = {i * B, j * B};
    for (int r = 0; r < 2; ++r)
      for (int c = 0; c < 2; ++c) dense.block(at[r], at[c], B, B) += K.block(r * B, c * B, B, B);
  };
  for (int r = 0; r < N; ++r)
    for (int c = 0; c < N; ++c) {
      const int i = r * N + c;
      if (c + 1 < N) link(i, i + 1);
      if (r + 1 < N) link(i, i + N);
      if (c + 1 < N && r + 1 < N) link(i, i + N + 1);  // a shear link
    }
  return dense.sparseView(0.0, 0.0);  // exact zeros stay out
}

Eigen::VectorXd solve_with(const BlockCholesky& cholesky, const Eigen::VectorXd& b) {
  Eigen::VectorXd x(b.size());
  cholesky.solve(b, x);
  return x;
}

// |x - x_dense| for the dense Cholesky's x: both are backward stable, so they
// agree to about cond(M) eps |x| <= 1.1e4 * 2.2e-16 |x|
double distance_to_dense(const Matrix& M, const BlockCholesky& cholesky, const Eigen::VectorXd& b) {
  const Eigen::VectorXd expected = Eigen::MatrixXd(M).llt().solve(b);
  return (solve_with(cholesky, b) - expected).norm() / expected.norm();
}

}  // namespace

TEST_CASE("the block Cholesky factor solves M x = b as the dense Cholesky does",
          "[numeric][linear][cholesky]") {
  // B = 1 factors the B = 3 system by scalars
  for (const auto& [built, B] : {std::pair{2, 2}, std::pair{3, 3}, std::pair{3, 1}}) {
    const Matrix M = grid_system(8, built, 7u + static_cast<unsigned>(built), 27);
    BlockCholesky cholesky;
    REQUIRE(cholesky.analyze(M, B));
    REQUIRE(cholesky.factorize(M));
    const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(M.rows(), -1.0, 2.0);
    INFO("B = " << B << ", L's entries " << cholesky.factor_entries());
    CHECK(distance_to_dense(M, cholesky, b) <= 1e-11);
    // Backward stable: |M x - b| <= c eps |M| |x|, and |x| <= |b| (M >= I)
    const Eigen::VectorXd x = solve_with(cholesky, b);
    CHECK((M * x - b).norm() <= 1e-13 * Eigen::MatrixXd(M).norm() * b.norm());
    // x and b may be one vector
    Eigen::VectorXd y = b;
    cholesky.solve(y, y);
    CHECK(y == x);
  }
}

TEST_CASE("the block Cholesky factor of a grid fills about as little as the scalar one",
          "[numeric][linear][cholesky]") {
  // Minimum degree orders the block graph about as well as the scalar one:
  // L's blocks hold about the scalar factor's entries plus the diagonal
  // blocks' upper triangles as zeros, a fifth more allowed (minimum degree
  // on two graphs breaks ties differently).  With the blocks left in their
  // natural order (row by row) the factor filled its band, 1.8 times the
  // entries, and failed this test.
  const int N = 24, B = 3;
  const Matrix M = grid_system(N, B, 3u);
  BlockCholesky cholesky;
  REQUIRE(cholesky.analyze(M, B));
  Eigen::SimplicialLLT<Matrix, Eigen::Lower, Eigen::AMDOrdering<int>> scalar(M);
  REQUIRE(scalar.info() == Eigen::Success);
  const double scalar_entries = static_cast<double>(scalar.matrixL().nestedExpression().nonZeros());
  const double upper_zeros = N * N * B * (B - 1) / 2.0;
  INFO("block " << cholesky.factor_entries() << ", scalar " << scalar_entries);
  CHECK(static_cast<double>(cholesky.factor_entries()) <= 1.2 * scalar_entries + upper_zeros);
}

TEST_CASE("the block Cholesky factor refactors new values in the analyzed pattern",
          "[numeric][linear][cholesky]") {
  // Two systems of one pattern (the same links, other G), each solved after
  // its own factorization: nothing of the first factorization or its solve
  // is left in the second
  const Matrix first = grid_system(6, 3, 1u), second = grid_system(6, 3, 2u);
  REQUIRE(first.nonZeros() == second.nonZeros());
  const Eigen::VectorXd b = Eigen::VectorXd::Ones(first.rows());
  BlockCholesky cholesky;
  REQUIRE(cholesky.analyze(first, 3));
  REQUIRE(cholesky.factorize(first));
  CHECK(distance_to_dense(first, cholesky, b) <= 1e-11);
  REQUIRE(cholesky.factorize(second));
  CHECK(distance_to_dense(second, cholesky, b) <= 1e-11);
  // A failed factorization leaves the next one sound
  Matrix indefinite = second;
  indefinite.coeffRef(0, 0) -= 1e5;
  CHECK_FALSE(cholesky.factorize(indefinite));
  REQUIRE(cholesky.factorize(first));
  CHECK(distance_to_dense(first, cholesky, b) <= 1e-11);
}

TEST_CASE("the block Cholesky factor refuses an indefinite matrix and what it cannot analyze",
          "[numeric][linear][cholesky]") {
  Matrix M = grid_system(5, 3, 4u);
  BlockCholesky cholesky;
  CHECK_FALSE(cholesky.analyze(M, 0));
  CHECK_FALSE(cholesky.analyze(M, 4));
  CHECK_FALSE(cholesky.analyzed());
  const Matrix smaller = M.topLeftCorner(M.rows() - 1, M.cols() - 1);
  CHECK_FALSE(cholesky.analyze(smaller, 3));
  REQUIRE(cholesky.analyze(M, 3));
  CHECK_FALSE(cholesky.factorize(smaller));  // not the analyzed pattern
  // A negative mass on particle 12: its diagonal entry, at most
  // 1 + 6 * 100 * 2 B^2 < 1.1e4, falls below zero (a rank-one change: one
  // eigenvalue below zero)
  M.coeffRef(36, 36) -= 2e4;
  CHECK_FALSE(cholesky.factorize(M));
  // A NaN is not definite either
  M.coeffRef(36, 36) = std::numeric_limits<double>::quiet_NaN();
  CHECK_FALSE(cholesky.factorize(M));
}
