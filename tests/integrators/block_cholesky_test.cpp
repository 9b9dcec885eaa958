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
// M = sum_i m_i I + sum over grid links (i, j) of the link's SPD block K
// added to blocks ii and jj and subtracted from ij and ji (a spring's
// stiffness h^2 k d d^T plus some of every direction), symmetric positive
// definite.  Particle `lone` has no links: its block holds its B diagonal
// scalars alone.
Matrix grid_system(int N, int B, unsigned seed, int lone = -1) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  const int n = N * N * B;
  Eigen::MatrixXd dense = Eigen::MatrixXd::Identity(n, n);
  const auto link = [&](int i, int j) {
    if (i == lone || j == lone) return;
    const Eigen::MatrixXd R = Eigen::MatrixXd::NullaryExpr(B, B, [&] { return uniform(random); });
    const Eigen::MatrixXd K = 100.0 * R * R.transpose() + Eigen::MatrixXd::Identity(B, B);
    dense.block(i * B, i * B, B, B) += K;
    dense.block(j * B, j * B, B, B) += K;
    dense.block(i * B, j * B, B, B) -= K;
    dense.block(j * B, i * B, B, B) -= K;
  };
  for (int r = 0; r < N; ++r)
    for (int c = 0; c < N; ++c) {
      const int i = r * N + c;
      if (c + 1 < N) link(i, i + 1);
      if (r + 1 < N) link(i, i + N);
      if (c + 1 < N && r + 1 < N) link(i, i + N + 1);  // a shear link
    }
  return dense.sparseView(0.0, 0.0);  // the zeros of the lone block stay out
}

Eigen::VectorXd solve_with(const BlockCholesky& cholesky, const Eigen::VectorXd& b) {
  Eigen::VectorXd x(b.size());
  cholesky.solve(b, x);
  return x;
}

}  // namespace

TEST_CASE("the block Cholesky factor solves M x = b as the dense Cholesky does",
          "[numeric][linear][cholesky]") {
  for (const int B : {2, 3}) {
    const Matrix M = grid_system(8, B, 7u + static_cast<unsigned>(B), 27);
    BlockCholesky cholesky;
    REQUIRE(cholesky.analyze(M, B));
    REQUIRE(cholesky.factorize(M));
    const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(M.rows(), -1.0, 2.0);
    const Eigen::VectorXd expected = Eigen::MatrixXd(M).llt().solve(b);
    const Eigen::VectorXd x = solve_with(cholesky, b);
    INFO("B = " << B << ", L's entries " << cholesky.factor_entries());
    // Both backward stable: the solutions agree to cond(M) eps (cond ~ 1e5 here)
    CHECK((x - expected).norm() <= 1e-10 * expected.norm());
    CHECK((M * x - b).norm() <= 1e-13 * b.norm() * Eigen::MatrixXd(M).norm());
    // x and b may be one vector
    Eigen::VectorXd y = b;
    cholesky.solve(y, y);
    CHECK(y == x);
  }
}

TEST_CASE("the block Cholesky factor of a grid fills about as little as the scalar one",
          "[numeric][linear][cholesky]") {
  // Minimum degree orders the block graph as well as the scalar one: L's
  // blocks hold as many entries as the scalar factor, plus the diagonal
  // blocks' upper triangles as zeros (on this grid exactly that; a fifth
  // more is allowed, as minimum degree on two graphs may break ties
  // differently).  Left in the natural order (row by row) the factor fills
  // its band, N + 1 blocks a column: 1.8 times the entries at N = 24.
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
  CHECK(cholesky.factor_flops() > 0.0);
}

TEST_CASE("the block Cholesky factor refactors new values in the analyzed pattern",
          "[numeric][linear][cholesky]") {
  const Matrix first = grid_system(6, 3, 1u), second = grid_system(6, 3, 2u);
  BlockCholesky cholesky;
  REQUIRE(cholesky.analyze(first, 3));
  REQUIRE(cholesky.factorize(first));
  REQUIRE(cholesky.factorize(second));
  const Eigen::VectorXd b = Eigen::VectorXd::Ones(second.rows());
  const Eigen::VectorXd expected = Eigen::MatrixXd(second).llt().solve(b);
  CHECK((solve_with(cholesky, b) - expected).norm() <= 1e-10 * expected.norm());
}

TEST_CASE("the block Cholesky factor refuses an indefinite matrix and odd block sizes",
          "[numeric][linear][cholesky]") {
  Matrix M = grid_system(5, 3, 4u);
  BlockCholesky cholesky;
  CHECK_FALSE(cholesky.analyze(M, 1));
  CHECK_FALSE(cholesky.analyze(M, 4));
  CHECK_FALSE(cholesky.analyzed());
  CHECK_FALSE(cholesky.analyze(M.topLeftCorner(M.rows() - 1, M.cols() - 1), 3));
  REQUIRE(cholesky.analyze(M, 3));
  // A negative mass on particle 12: one eigenvalue below zero
  M.coeffRef(36, 36) -= 1e4;
  CHECK_FALSE(cholesky.factorize(M));
  // A NaN is not definite either
  M.coeffRef(36, 36) = std::numeric_limits<double>::quiet_NaN();
  CHECK_FALSE(cholesky.factorize(M));
}
