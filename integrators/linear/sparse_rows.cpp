#include "sparse_rows.hpp"

#include <cassert>

namespace stepwise {

const RowLoop& one_thread() {
  static const RowLoop loop;
  return loop;
}

void SparseRows::assign(const Eigen::SparseMatrix<double>& A, const RowLoop& loop) {
  // A transposed by counting: the entries of each row, then their places
  // column by column, so each row's columns come in increasing order
  using Matrix = Eigen::SparseMatrix<double>;
  rows_ = A.rows();
  cols_ = A.cols();
  loop_ = &loop;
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

// row(i, begin, end): row i's entries are [begin, end) of the value and
// column arrays
template <class Row>
void SparseRows::over_rows(const Row& row) const {
  const int* start = start_.data();
  const auto rows_of = [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i) row(i, start[i], start[i + 1]);
  };
  const auto n = static_cast<std::size_t>(rows_);
  if (nonzeros() >= parallel_nonzeros)
    (*loop_)(n, rows_of);
  else
    rows_of(0, n);
}

void SparseRows::multiply(const Eigen::VectorXd& x, Eigen::VectorXd& y) const {
  assert(x.size() == cols_ && &x != &y);
  y.resize(rows_);
  const double* value = value_.data();
  const int* column = column_.data();
  over_rows([&](std::size_t i, int begin, int end) {
    double sum = 0.0;
    for (int k = begin; k < end; ++k) sum += value[k] * x[column[k]];
    y[static_cast<Eigen::Index>(i)] = sum;
  });
}

void SparseRows::add_product(const Eigen::VectorXd& x, Eigen::VectorXd& y) const {
  assert(x.size() == cols_ && y.size() == rows_ && &x != &y);
  const double* value = value_.data();
  const int* column = column_.data();
  over_rows([&](std::size_t i, int begin, int end) {
    double sum = y[static_cast<Eigen::Index>(i)];
    for (int k = begin; k < end; ++k) sum += value[k] * x[column[k]];
    y[static_cast<Eigen::Index>(i)] = sum;
  });
}

void SparseRows::residual(const Eigen::VectorXd& b, const Eigen::VectorXd& x,
                          Eigen::VectorXd& r) const {
  assert(x.size() == cols_ && b.size() == rows_ && &x != &r);
  r.resize(rows_);
  const double* value = value_.data();
  const int* column = column_.data();
  over_rows([&](std::size_t i, int begin, int end) {
    double sum = b[static_cast<Eigen::Index>(i)];
    for (int k = begin; k < end; ++k) sum -= value[k] * x[column[k]];
    r[static_cast<Eigen::Index>(i)] = sum;
  });
}

}  // namespace stepwise
