#include "sparse_rows.hpp"

#include <algorithm>
#include <cassert>

namespace stepwise {

using Matrix = Eigen::SparseMatrix<double>;

const RowLoop& one_thread() {
  static const RowLoop loop;
  return loop;
}

namespace {

// Column j of the column-major A (compressed or not): its entries are
// [begin(j), begin(j) + size(j)) of the row indices and values, by increasing row
struct Columns {
  explicit Columns(const Matrix& A)
      : outer(A.outerIndexPtr()),
        sizes(A.innerNonZeroPtr()),
        row(A.innerIndexPtr()),
        value(A.valuePtr()) {}
  int begin(Eigen::Index j) const { return outer[j]; }
  int size(Eigen::Index j) const { return sizes ? sizes[j] : outer[j + 1] - outer[j]; }
  const int *outer, *sizes, *row;
  const double* value;
};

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
  rows_ = A.rows();
  cols_ = A.cols();
  loop_ = &loop;
  // By blocks where their zeros add at most half the entries again
  const bool blocks = block >= 2 && block <= 3 && rows_ % block == 0 && cols_ % block == 0 &&
                      2 * count_blocks(A, block) * block * block <= 3 * A.nonZeros();
  if (blocks)
    assign_blocks(A, block);
  else
    assign_rows(A);
}

// The B x B blocks that hold A's entries, counted by block row into start_
// (from start_[1]); seen_[I] is the last block column that reached block row I
Eigen::Index SparseRows::count_blocks(const Matrix& A, Eigen::Index B) {
  const Columns columns(A);
  const auto block_rows = static_cast<std::size_t>(rows_ / B);
  start_.assign(block_rows + 1, 0);
  seen_.assign(block_rows, -1);
  for (Eigen::Index j = 0; j < A.cols(); ++j) {
    const auto J = static_cast<int>(j / B);
    for (int k = columns.begin(j); k < columns.begin(j) + columns.size(j); ++k)
      if (const auto I = static_cast<std::size_t>(columns.row[k] / B); seen_[I] != J) {
        seen_[I] = J;
        ++start_[I + 1];
      }
  }
  Eigen::Index blocks = 0;
  for (std::size_t I = 0; I < block_rows; ++I) blocks += start_[I + 1];
  return blocks;
}

void SparseRows::assign_rows(const Matrix& A) {
  // A transposed by counting: the entries of each row, then their places
  // column by column, so each row's columns come in increasing order
  block_ = 1;
  start_.assign(static_cast<std::size_t>(rows_) + 1, 0);
  for (Eigen::Index j = 0; j < A.outerSize(); ++j)
    for (Matrix::InnerIterator it(A, j); it; ++it) ++start_[static_cast<std::size_t>(it.row()) + 1];
  for (std::size_t i = 0; i < static_cast<std::size_t>(rows_); ++i) start_[i + 1] += start_[i];
  const auto entries = static_cast<std::size_t>(start_.back());
  column_.resize(entries);
  value_.resize(entries);
  next_.assign(start_.begin(), start_.end() - 1);
  for (Eigen::Index j = 0; j < A.outerSize(); ++j)
    for (Matrix::InnerIterator it(A, j); it; ++it) {
      const auto at = static_cast<std::size_t>(next_[static_cast<std::size_t>(it.row())]++);
      column_[at] = static_cast<int>(j);
      value_[at] = it.value();
    }
}

void SparseRows::assign_blocks(const Matrix& A, Eigen::Index B) {
  // The same transposition by blocks (count_blocks has counted them): block
  // columns in increasing order, a block's missing entries zero.  An entry
  // whose block row I was last reached by this block column J goes to the
  // last block placed in row I.
  block_ = B;
  const Columns columns(A);
  const auto block_rows = static_cast<std::size_t>(rows_ / B);
  for (std::size_t I = 0; I < block_rows; ++I) start_[I + 1] += start_[I];
  const auto blocks = static_cast<std::size_t>(start_.back());
  const auto area = static_cast<std::size_t>(B * B);
  column_.resize(blocks);
  value_.resize(blocks * area);
  next_.assign(start_.begin(), start_.end() - 1);
  seen_.assign(block_rows, -1);
  for (Eigen::Index j = 0; j < A.cols(); ++j) {
    const auto J = static_cast<int>(j / B);
    for (int k = columns.begin(j); k < columns.begin(j) + columns.size(j); ++k) {
      const auto I = static_cast<std::size_t>(columns.row[k] / B);
      if (seen_[I] != J) {
        seen_[I] = J;
        const auto at = static_cast<std::size_t>(next_[I]++);
        column_[at] = J;
        std::fill_n(value_.data() + at * area, area, 0.0);
      }
      const auto at = static_cast<std::size_t>(next_[I] - 1);
      value_[at * area + static_cast<std::size_t>(B * (j % B) + columns.row[k] % B)] =
          columns.value[k];
    }
  }
}

template <bool Subtract, class First>
void SparseRows::over_rows(const Eigen::VectorXd& x, const First& first,
                           Eigen::VectorXd& out) const {
  const int* start = start_.data();
  const int* column = column_.data();
  const double* value = value_.data();
  const double* in = x.data();
  double* result = out.data();
  const auto pieces = [&](std::size_t begin, std::size_t end) {
    switch (block_) {
      case 2:
        return row_sums<2, Subtract>(start, column, value, in, first, result, begin, end);
      case 3:
        return row_sums<3, Subtract>(start, column, value, in, first, result, begin, end);
      default:
        return row_sums<1, Subtract>(start, column, value, in, first, result, begin, end);
    }
  };
  const auto units = static_cast<std::size_t>(rows_ / block_);
  if (nonzeros() >= parallel_nonzeros)
    (*loop_)(units, pieces);
  else
    pieces(0, units);
}

void SparseRows::multiply(const Eigen::VectorXd& x, Eigen::VectorXd& y) const {
  assert(x.size() == cols_ && &x != &y);
  y.resize(rows_);
  over_rows<false>(
      x, [](std::size_t) { return 0.0; }, y);
}

void SparseRows::add_product(const Eigen::VectorXd& x, Eigen::VectorXd& y) const {
  assert(x.size() == cols_ && y.size() == rows_ && &x != &y);
  over_rows<false>(
      x, [&](std::size_t i) { return y[static_cast<Eigen::Index>(i)]; }, y);
}

void SparseRows::residual(const Eigen::VectorXd& b, const Eigen::VectorXd& x,
                          Eigen::VectorXd& r) const {
  assert(x.size() == cols_ && b.size() == rows_ && &x != &r);
  r.resize(rows_);
  over_rows<true>(
      x, [&](std::size_t i) { return b[static_cast<Eigen::Index>(i)]; }, r);
}

}  // namespace stepwise
