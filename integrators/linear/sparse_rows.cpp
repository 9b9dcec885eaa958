#include "sparse_rows.hpp"

#include <algorithm>
#include <cassert>
#include <stdexcept>
#include <string>

namespace stepwise {

using Matrix = Eigen::SparseMatrix<double>;

const RowLoop& one_thread() {
  static const RowLoop loop;
  return loop;
}

namespace {

// out_i = first(i) + (or -) sum_k a_ik x_k over the units [begin, end): rows
// (B = 1) or block rows (B > 1, blocks stored by columns), each row's terms
// added in increasing column order
template <int B, bool Subtract, class First>
void row_sums(const int* start, const int* column, const double* value, const double* x,
              const First& first, double* out, std::size_t begin, std::size_t end) {
  for (std::size_t I = begin; I < end; ++I) {
    double sum[B];
    for (int r = 0; r < B; ++r) sum[r] = first(B * I + r);
    for (int k = start[I]; k < start[I + 1]; ++k) {
      const double* a = value + std::size_t{B * B} * static_cast<std::size_t>(k);
      const double* x_block = x + B * column[k];
      for (int c = 0; c < B; ++c)
        for (int r = 0; r < B; ++r) {
          if constexpr (Subtract)
            sum[r] -= a[B * c + r] * x_block[c];
          else
            sum[r] += a[B * c + r] * x_block[c];
        }
    }
    for (int r = 0; r < B; ++r) out[B * I + r] = sum[r];
  }
}

}  // namespace

void SparseRows::assign(const Matrix& A, const RowLoop& loop, Eigen::Index block) {
  loop_ = &loop;
  // By blocks where their zeros add at most half the entries again
  if (block >= 2 && block <= 3 && A.rows() % block == 0 && A.cols() % block == 0) {
    const Eigen::Index entries = to_block_rows(A, block, m_, work_, &places_);
    if (2 * m_.blocks() * block * block <= 3 * entries) return;
  }
  to_block_rows(A, 1, m_, work_, &places_);
}

bool SparseRows::assign_values(const Matrix& A) {
  if (!A.isCompressed() || A.rows() != rows() || A.cols() != cols() || places_.empty() ||
      places_.size() != static_cast<std::size_t>(A.nonZeros()))
    return false;
  const double* value = A.valuePtr();
  for (std::size_t k = 0; k < places_.size(); ++k) m_.value[places_[k]] = value[k];
  return true;
}

void SparseRows::assign(BlockRows& A, const RowLoop& loop) {
  if (A.block < 1 || A.block > 3)  // the products know blocks of 1, 2 and 3
    throw std::invalid_argument("SparseRows takes blocks of 1, 2 or 3 rows, not " +
                                std::to_string(A.block));
  loop_ = &loop;
  std::swap(m_, A);
  places_.clear();
}

template <bool Subtract, class First>
void SparseRows::over_rows(const Eigen::VectorXd& x, const First& first,
                           Eigen::VectorXd& out) const {
  const int* start = m_.start.data();
  const int* column = m_.column.data();
  const double* value = m_.value.data();
  const double* in = x.data();
  double* result = out.data();
  const auto pieces = [&](std::size_t begin, std::size_t end) {
    switch (m_.block) {
      case 2:
        return row_sums<2, Subtract>(start, column, value, in, first, result, begin, end);
      case 3:
        return row_sums<3, Subtract>(start, column, value, in, first, result, begin, end);
      default:
        return row_sums<1, Subtract>(start, column, value, in, first, result, begin, end);
    }
  };
  const auto units = static_cast<std::size_t>(m_.block_rows);
  if (nonzeros() >= parallel_nonzeros)
    (*loop_)(units, pieces);
  else
    pieces(0, units);
}

void SparseRows::multiply(const Eigen::VectorXd& x, Eigen::VectorXd& y) const {
  assert(x.size() == cols() && &x != &y);
  y.resize(rows());
  over_rows<false>(
      x, [](std::size_t) { return 0.0; }, y);
}

void SparseRows::add_product(const Eigen::VectorXd& x, Eigen::VectorXd& y) const {
  assert(x.size() == cols() && y.size() == rows() && &x != &y);
  over_rows<false>(
      x, [&](std::size_t i) { return y[static_cast<Eigen::Index>(i)]; }, y);
}

void SparseRows::residual(const Eigen::VectorXd& b, const Eigen::VectorXd& x,
                          Eigen::VectorXd& r) const {
  assert(x.size() == cols() && b.size() == rows() && &x != &r);
  r.resize(rows());
  over_rows<true>(
      x, [&](std::size_t i) { return b[static_cast<Eigen::Index>(i)]; }, r);
}

}  // namespace stepwise
