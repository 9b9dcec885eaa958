// The sparse products by rows (sparse_rows.hpp) and the Krylov solvers and
// multigrid built on them: each row's sum runs left to right from its start
// value, as Eigen's column-major product adds to that row, so every split of
// the rows over threads gives Eigen's bits, and so does one thread.
#include "integrators/linear/sparse_rows.hpp"

#include <algorithm>
#include <atomic>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstring>
#include <thread>
#include <vector>

#include "integrators/linear/algebraic_multigrid.hpp"
#include "integrators/linear/bicgstab.hpp"
#include "laplacian.hpp"

using namespace stepwise;
using Matrix = Eigen::SparseMatrix<double>;
using stepwise::testing::laplacian;
using stepwise::testing::laplacian_in_blocks;

namespace {

// Rows on real threads in uneven pieces ([0, n/7), [n/7, n/2), [n/2, n)),
// the last piece started first; counts the loops it ran
class UnevenThreads final : public RowLoop {
 public:
  mutable std::atomic<int> loops{0};
  void run(std::size_t n, const void* body, Task task) const override {
    ++loops;
    const std::size_t cut[] = {0, n / 7, n / 2, n};
    std::vector<std::thread> threads;
    for (int piece = 2; piece >= 0; --piece)
      threads.emplace_back([=] { task(body, cut[piece], cut[piece + 1]); });
    for (std::thread& thread : threads) thread.join();
  }
};

// The same bits, -0 and +0 told apart
bool same_bits(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  return a.size() == b.size() &&
         std::memcmp(a.data(), b.data(), sizeof(double) * static_cast<std::size_t>(a.size())) == 0;
}

// M's three products with x (and b) have the bits of Eigen's with A
void check_products(const SparseRows& M, const Matrix& A, const Eigen::VectorXd& x,
                    const Eigen::VectorXd& b) {
  const Eigen::VectorXd expected_product = A * x;
  Eigen::VectorXd expected_sum = b;
  expected_sum.noalias() += A * x;
  Eigen::VectorXd expected_residual = b;
  expected_residual.noalias() -= A * x;
  Eigen::VectorXd product, sum = b, residual;
  M.multiply(x, product);
  M.add_product(x, sum);
  M.residual(b, x, residual);
  CHECK(same_bits(product, expected_product));
  CHECK(same_bits(sum, expected_sum));
  CHECK(same_bits(residual, expected_residual));
}

// n x n, nonsymmetric, about 12 entries a row over six orders of magnitude
// (so the order of a row's sum shows in its last bits); row 5 is empty and
// row 6 holds a stored zero, which products keep as Eigen's do
Matrix scattered(int n) {
  std::vector<Eigen::Triplet<double>> entries;
  for (int i = 0; i < n; ++i) {
    if (i == 5) continue;
    if (i == 6) entries.emplace_back(i, 0, 0.0);
    entries.emplace_back(i, i, 4.0 + std::sin(i));
    for (int k = 1; k <= 11; ++k) {
      const int j = static_cast<int>((static_cast<long>(i) * 7919 + k * 104729) % n);
      entries.emplace_back(i, j, std::pow(10.0, (k % 7) - 3) * std::cos(i + 3.0 * k));
    }
  }
  Matrix A(n, n);
  A.setFromTriplets(entries.begin(), entries.end());
  return A;
}

}  // namespace

TEST_CASE("products by rows have the bits of Eigen's, on one thread and split over three",
          "[unit][linear][threads]") {
  const Matrix A = scattered(3000);
  REQUIRE(A.nonZeros() >= SparseRows::parallel_nonzeros);
  const Eigen::VectorXd x = Eigen::VectorXd::LinSpaced(3000, -2.0, 3.0).array().sin();
  const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(3000, 0.5, 1.5).array().exp();
  REQUIRE(A.coeff(6, 0) == 0.0);
  const Eigen::VectorXd expected_product = A * x;

  // A row summed right to left differs from Eigen's somewhere: the
  // comparisons below see the order, not only the value
  const Eigen::SparseMatrix<double, Eigen::RowMajor> rows = A;
  bool order_shows = false;
  for (Eigen::Index i = 0; i < rows.rows() && !order_shows; ++i) {
    double backwards = 0.0;
    for (int k = rows.outerIndexPtr()[i + 1] - 1; k >= rows.outerIndexPtr()[i]; --k)
      backwards += rows.valuePtr()[k] * x[rows.innerIndexPtr()[k]];
    order_shows = backwards != expected_product[i];
  }
  REQUIRE(order_shows);

  // A copy made by inserts, not compressed, gives the same rows
  Matrix uncompressed(A.rows(), A.cols());
  uncompressed.reserve(Eigen::VectorXi::Constant(A.cols(), 16));
  for (Eigen::Index j = 0; j < A.outerSize(); ++j)
    for (Matrix::InnerIterator it(A, j); it; ++it) uncompressed.insert(it.row(), j) = it.value();
  REQUIRE_FALSE(uncompressed.isCompressed());

  const UnevenThreads threads;
  for (const Matrix* source : {&A, static_cast<const Matrix*>(&uncompressed)})
    for (const RowLoop* loop : {&one_thread(), static_cast<const RowLoop*>(&threads)}) {
      const SparseRows M(*source, *loop);
      check_products(M, A, x, b);
      Eigen::VectorXd product;
      M.multiply(x, product);
      CHECK(product[5] == 0.0);  // the empty row
      CHECK(std::signbit(product[5]) == std::signbit(expected_product[5]));
    }
  CHECK(threads.loops == 8);  // four products of each matrix on the threads
  // Below 20000 nonzeros a product stays on the caller
  const SparseRows small(scattered(100), threads);
  Eigen::VectorXd y;
  small.multiply(Eigen::VectorXd::Ones(100), y);
  CHECK(threads.loops == 8);
}

// (B R) x (B C) in B x B blocks, about 9 a block row (the diagonal one
// where it exists) over six orders of magnitude; with `missing`, every
// fifth block lacks its entry (0, 1) (and (2, 0) for B = 3), block row 7
// is empty and the first row of block row 11 too (its blocks' first rows
// all padding)
Matrix in_blocks(int R, int C, int B, bool missing) {
  std::vector<Eigen::Triplet<double>> entries;
  for (int I = 0; I < R; ++I)
    for (int k = 0; k < 9; ++k) {
      if (missing && I == 7) continue;
      const int J = k == 0 ? I % C : static_cast<int>((I * 7919L + k * 104729L) % C);
      for (int c = 0; c < B; ++c)
        for (int r = 0; r < B; ++r) {
          if (missing && (I + k) % 5 == 0 && ((r == 0 && c == 1) || (r == 2 && c == 0))) continue;
          if (missing && I == 11 && r == 0) continue;
          entries.emplace_back(B * I + r, B * J + c,
                               std::pow(10.0, (k + r + c) % 7 - 3) * std::cos(I + 3.0 * k + r - c));
        }
    }
  Matrix A(B * R, B * C);
  A.setFromTriplets(entries.begin(), entries.end());
  return A;
}

TEST_CASE("products by 2 x 2 and 3 x 3 blocks have the bits of Eigen's, whole or with missing "
          "entries",
          "[unit][linear][threads]") {
  // A block row sums its rows side by side, each over its columns in
  // increasing order: Eigen's order.  A missing entry is stored as a zero,
  // whose term 0 x_j = +-0 changes no sum (b has no -0 start).
  const UnevenThreads threads;
  for (const int B : {2, 3})
    for (const bool missing : {false, true})
      for (const int C : {1000, 400}) {  // square, and rectangular as the multigrid's P
        INFO(B << " x " << B << " blocks, " << C << " block columns" << (missing ? ", missing" : ""));
        const Matrix A = in_blocks(1000, C, B, missing);
        REQUIRE(A.nonZeros() >= SparseRows::parallel_nonzeros);
        const Eigen::VectorXd x = Eigen::VectorXd::LinSpaced(A.cols(), -2.0, 3.0).array().sin();
        const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(A.rows(), 0.5, 1.5).array().exp();
        // A copy made by inserts, not compressed, gives the same blocks
        Matrix uncompressed(A.rows(), A.cols());
        uncompressed.reserve(Eigen::VectorXi::Constant(A.cols(), 32));
        for (Eigen::Index j = 0; j < A.outerSize(); ++j)
          for (Matrix::InnerIterator it(A, j); it; ++it)
            uncompressed.insert(it.row(), j) = it.value();
        REQUIRE_FALSE(uncompressed.isCompressed());
        for (const Matrix* source : {&A, static_cast<const Matrix*>(&uncompressed)})
          for (const RowLoop* loop : {&one_thread(), static_cast<const RowLoop*>(&threads)}) {
            const int loops = threads.loops;
            const SparseRows M(*source, *loop, B);
            REQUIRE(M.block() == B);
            CHECK(M.nonzeros() >= A.nonZeros());
            check_products(M, A, x, b);
            CHECK(threads.loops == loops + (loop == &threads ? 3 : 0));  // on the threads
          }
      }
  // Entries that fill too little of their blocks stay in rows: the scattered
  // matrix, and 3 x 3 blocks read as 2 x 2 ones, which they do not align with
  CHECK(SparseRows(scattered(3000), one_thread(), 3).block() == 1);
  CHECK(SparseRows(in_blocks(1000, 1000, 3, false), one_thread(), 2).block() == 1);
  CHECK(SparseRows(in_blocks(1000, 1000, 3, false), one_thread(), 4).block() == 1);
}

TEST_CASE("new values on the same pattern give the products of a new matrix", "[unit][linear]") {
  // assign_values places each stored value where assign put the last
  // matrix's: the products are those of a SparseRows made from the new matrix
  for (const int B : {1, 3})
    for (const bool missing : {false, true}) {
      INFO("blocks of " << B << (missing ? ", missing entries" : ""));
      const Matrix A = B == 1 ? scattered(2000) : in_blocks(600, 600, 3, missing);
      Matrix A2 = A;
      for (Eigen::Index k = 0; k < A2.nonZeros(); ++k)
        A2.valuePtr()[k] = std::sin(3.0 * static_cast<double>(k)) + 0.25;
      SparseRows M(A, one_thread(), B);
      REQUIRE(M.assign_values(A2));
      const Eigen::VectorXd x = Eigen::VectorXd::LinSpaced(A.cols(), -2.0, 3.0).array().sin();
      const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(A.rows(), 0.5, 1.5).array().exp();
      check_products(M, A2, x, b);
    }
  // What it cannot place, it refuses, changing nothing
  const Matrix A = scattered(500);
  SparseRows M(A);
  Matrix fewer = A;
  fewer.coeffRef(0, 0) = 0.0;
  fewer.prune(0.0);
  REQUIRE(fewer.nonZeros() < A.nonZeros());
  CHECK_FALSE(M.assign_values(fewer));
  Matrix uncompressed = A;
  uncompressed.uncompress();
  CHECK_FALSE(M.assign_values(uncompressed));
  SparseRows from_uncompressed(uncompressed);
  CHECK_FALSE(from_uncompressed.assign_values(A));
  BlockRows blocks;
  BlockRowsWork work;
  to_block_rows(A, 1, blocks, work);
  M.assign(blocks);
  CHECK_FALSE(M.assign_values(A));
  const Eigen::VectorXd x = Eigen::VectorXd::LinSpaced(A.cols(), -2.0, 3.0).array().sin();
  const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(A.rows(), 0.5, 1.5).array().exp();
  check_products(M, A, x, b);
}

TEST_CASE("BiCGSTAB with the multigrid on three threads has the bits of one thread",
          "[unit][linear][multigrid][threads]") {
  // 128^2 unknowns: the fine level's products are above the threshold, on
  // the threads; the coarser levels' below it.  And by 3 x 3 blocks (64^2
  // nodes), every level stored by blocks
  for (const int block : {1, 3}) {
    INFO("block " << block);
    const Matrix A = block == 1 ? laplacian(128) : laplacian_in_blocks(64);
    const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(A.rows(), -1.0, 1.0).array().cos();
    const UnevenThreads threads;
    std::vector<Eigen::VectorXd> solutions;
    std::vector<int> iterations;
    for (const RowLoop* loop : {&one_thread(), static_cast<const RowLoop*>(&threads)}) {
      const SparseRows A_rows(A, *loop, block);
      REQUIRE(A_rows.block() == block);
      AlgebraicMultigrid multigrid;
      REQUIRE(multigrid.setup(A, A_rows, block));
      Bicgstab krylov;
      Eigen::VectorXd x;
      const Bicgstab::Outcome outcome = krylov.solve(A_rows, multigrid, b, x, 1e-10, 100);
      REQUIRE(outcome.converged);
      solutions.push_back(x);
      iterations.push_back(outcome.iterations);
    }
    CHECK(threads.loops > 0);
    CHECK(iterations[0] == iterations[1]);
    CHECK(same_bits(solutions[0], solutions[1]));
  }
}
