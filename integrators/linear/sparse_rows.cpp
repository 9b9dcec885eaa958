#include "sparse_rows.hpp"

#include <cassert>

namespace stepwise {

const RowLoop& one_thread() {
  static const RowLoop loop;
  return loop;
}

void SparseRows::assign(const Eigen::SparseMatrix<double>& A, const RowLoop& loop) {
  A_ = A;  // by rows, each row's columns in increasing order
  A_.makeCompressed();
  loop_ = &loop;
}

// row(i, begin, end): row i's entries are [begin, end) of the value and
// column arrays
template <class Row>
void SparseRows::over_rows(const Row& row) const {
  const int* start = A_.outerIndexPtr();
  const auto rows_of = [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i) row(i, start[i], start[i + 1]);
  };
  const auto n = static_cast<std::size_t>(A_.rows());
  if (A_.nonZeros() >= parallel_nonzeros)
    (*loop_)(n, rows_of);
  else
    rows_of(0, n);
}

void SparseRows::multiply(const Eigen::VectorXd& x, Eigen::VectorXd& y) const {
  assert(x.size() == A_.cols() && &x != &y);
  y.resize(A_.rows());
  const double* value = A_.valuePtr();
  const int* column = A_.innerIndexPtr();
  over_rows([&](std::size_t i, int begin, int end) {
    double sum = 0.0;
    for (int k = begin; k < end; ++k) sum += value[k] * x[column[k]];
    y[static_cast<Eigen::Index>(i)] = sum;
  });
}

void SparseRows::add_product(const Eigen::VectorXd& x, Eigen::VectorXd& y) const {
  assert(x.size() == A_.cols() && y.size() == A_.rows() && &x != &y);
  const double* value = A_.valuePtr();
  const int* column = A_.innerIndexPtr();
  over_rows([&](std::size_t i, int begin, int end) {
    double sum = y[static_cast<Eigen::Index>(i)];
    for (int k = begin; k < end; ++k) sum += value[k] * x[column[k]];
    y[static_cast<Eigen::Index>(i)] = sum;
  });
}

void SparseRows::residual(const Eigen::VectorXd& b, const Eigen::VectorXd& x,
                          Eigen::VectorXd& r) const {
  assert(x.size() == A_.cols() && b.size() == A_.rows() && &x != &r);
  r.resize(A_.rows());
  const double* value = A_.valuePtr();
  const int* column = A_.innerIndexPtr();
  over_rows([&](std::size_t i, int begin, int end) {
    double sum = b[static_cast<Eigen::Index>(i)];
    for (int k = begin; k < end; ++k) sum -= value[k] * x[column[k]];
    r[static_cast<Eigen::Index>(i)] = sum;
  });
}

}  // namespace stepwise
