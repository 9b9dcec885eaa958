// Sparse matrices by B x B blocks (block_rows.hpp): the conversion from
// Eigen's, the product and the transpose the multigrid's setup builds its
// levels with, each against Eigen's dense arithmetic on the same matrices.
#include "integrators/linear/block_rows.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <vector>

using namespace stepwise;
using Matrix = Eigen::SparseMatrix<double>;

namespace {

// An m x n matrix with entries in about a third of its places, some blocks
// whole, some with one entry, most empty (a fixed pseudo-random pattern)
Matrix scattered(Eigen::Index m, Eigen::Index n, unsigned seed) {
  std::vector<Eigen::Triplet<double>> entries;
  unsigned state = seed;
  const auto next = [&] { return state = state * 1103515245u + 12345u, (state >> 8) % 1000; };
  for (Eigen::Index i = 0; i < m; ++i)
    for (Eigen::Index j = 0; j < n; ++j)
      if (next() < 330) entries.emplace_back(i, j, (static_cast<double>(next()) - 500.0) / 97.0);
  Matrix A(m, n);
  A.setFromTriplets(entries.begin(), entries.end());
  return A;
}

}  // namespace

TEST_CASE("a matrix by blocks holds Eigen's entries and zeros elsewhere", "[linear][blocks]") {
  for (const Eigen::Index B : {1, 2, 3}) {
    const Matrix A = scattered(12 * B, 9 * B, 7u + static_cast<unsigned>(B));
    BlockRows blocks;
    BlockRowsWork work;
    INFO("B = " << B);
    CHECK(to_block_rows(A, B, blocks, work) == A.nonZeros());
    CHECK(blocks.rows() == A.rows());
    CHECK(blocks.cols() == A.cols());
    CHECK(Eigen::MatrixXd(to_dense(blocks)) == Eigen::MatrixXd(A));
    // Each block row's block columns increase
    for (Eigen::Index I = 0; I < blocks.block_rows; ++I)
      for (int k = blocks.start[I] + 1; k < blocks.start[I + 1]; ++k)
        CHECK(blocks.column[k - 1] < blocks.column[k]);
    // From an uncompressed matrix (entries inserted one by one): the same
    Matrix uncompressed(A.rows(), A.cols());
    uncompressed.reserve(Eigen::VectorXi::Constant(A.cols(), static_cast<int>(A.rows())));
    for (Eigen::Index j = 0; j < A.outerSize(); ++j)
      for (Matrix::InnerIterator it(A, j); it; ++it) uncompressed.insert(it.row(), j) = it.value();
    REQUIRE_FALSE(uncompressed.isCompressed());
    BlockRows again;
    to_block_rows(uncompressed, B, again, work);
    CHECK(again.start == blocks.start);
    CHECK(again.column == blocks.column);
    CHECK(again.value == blocks.value);
  }
}

TEST_CASE("the product by blocks is the matrix product, and the transpose exact",
          "[linear][blocks]") {
  for (const Eigen::Index B : {1, 2, 3, 4}) {  // 4: the block size known at run time only
    const Matrix A = scattered(10 * B, 7 * B, 3u + static_cast<unsigned>(B));
    const Matrix C = scattered(7 * B, 5 * B, 11u + static_cast<unsigned>(B));
    BlockRows a, c, product, product_again, t;
    BlockRowsWork work;
    BlockProductWork product_work;
    to_block_rows(A, B, a, work);
    to_block_rows(C, B, c, work);
    multiply(a, c, product, product_work);
    INFO("B = " << B);
    // Each entry sums n = 7 B products in another order than the dense
    // product: each sum is within n u (|A| |C|)_ij of the exact one
    // (Higham, Accuracy and Stability of Numerical Algorithms, 3.5), so the
    // two are within 2 n u (|A| |C|)_ij of each other
    const Eigen::MatrixXd dense_A(A), dense_C(C);
    const Eigen::MatrixXd expected = dense_A * dense_C;
    const double u = 0.5 * std::numeric_limits<double>::epsilon();  // unit round-off
    const Eigen::MatrixXd bound =
        2.0 * static_cast<double>(7 * B) * u * (dense_A.cwiseAbs() * dense_C.cwiseAbs());
    CHECK(((to_dense(product) - expected).cwiseAbs().array() <= bound.array()).all());
    CHECK(product.rows() == A.rows());
    CHECK(product.cols() == C.cols());
    // No block of the product is all zero, and none that holds an entry is missing
    for (Eigen::Index k = 0; k < product.blocks(); ++k) {
      const Eigen::Map<const Eigen::MatrixXd> block(product.at(static_cast<int>(k)), B, B);
      CHECK_FALSE((block.array() == 0.0).all());
    }
    // Again into the same arrays: the same matrix
    multiply(a, c, product_again, product_work);
    multiply(a, c, product_again, product_work);
    CHECK(product_again.value == product.value);
    CHECK(product_again.column == product.column);
    transpose(a, t);
    CHECK(to_dense(t) == Eigen::MatrixXd(A).transpose());
    for (Eigen::Index I = 0; I < t.block_rows; ++I)
      for (int k = t.start[I] + 1; k < t.start[I + 1]; ++k) CHECK(t.column[k - 1] < t.column[k]);
  }
}

TEST_CASE("a product's blocks that cancel are dropped", "[linear][blocks]") {
  // [1 1] [1; -1] = 0 by 1 x 1 blocks: the product has no block
  Matrix A(1, 2), C(2, 1);
  A.insert(0, 0) = 1.0;
  A.insert(0, 1) = 1.0;
  C.insert(0, 0) = 1.0;
  C.insert(1, 0) = -1.0;
  BlockRows a, c, product;
  BlockRowsWork work;
  BlockProductWork product_work;
  to_block_rows(A, 1, a, work);
  to_block_rows(C, 1, c, work);
  multiply(a, c, product, product_work);
  CHECK(product.blocks() == 0);
  CHECK(product.start == std::vector<int>{0, 0});
}
