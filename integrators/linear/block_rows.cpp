#include "block_rows.hpp"

#include <algorithm>
#include <cassert>

namespace stepwise {

using Matrix = Eigen::SparseMatrix<double>;

Eigen::Index to_block_rows(const Matrix& A, Eigen::Index B, BlockRows& out, BlockRowsWork& work,
                           std::vector<std::uint32_t>* places) {
  assert(B >= 1 && A.rows() % B == 0 && A.cols() % B == 0);
  // Column j of the column-major A (compressed or not): its entries are
  // [outer[j], outer[j] + size(j)) of the row indices and values, by increasing row
  const int* outer = A.outerIndexPtr();
  const int* sizes = A.innerNonZeroPtr();
  const int* row = A.innerIndexPtr();
  const double* value = A.valuePtr();
  const auto size = [&](Eigen::Index j) { return sizes ? sizes[j] : outer[j + 1] - outer[j]; };
  out.block = B;
  out.block_rows = A.rows() / B;
  out.block_cols = A.cols() / B;
  const auto block_rows = static_cast<std::size_t>(out.block_rows);
  // The blocks of each block row, counted: seen[I] is the last block column
  // that reached block row I
  out.start.assign(block_rows + 1, 0);
  work.seen.assign(block_rows, -1);
  Eigen::Index entries = 0;
  for (Eigen::Index j = 0; j < A.cols(); ++j) {
    const auto J = static_cast<int>(j / B);
    entries += size(j);
    for (int k = outer[j]; k < outer[j] + size(j); ++k)
      if (const auto I = static_cast<std::size_t>(row[k] / B); work.seen[I] != J) {
        work.seen[I] = J;
        ++out.start[I + 1];
      }
  }
  for (std::size_t I = 0; I < block_rows; ++I) out.start[I + 1] += out.start[I];
  // A transposed by blocks: column by column, so each block row's block
  // columns come in increasing order.  An entry whose block row I was last
  // reached by this block column J goes to the last block placed in row I.
  const auto blocks = static_cast<std::size_t>(out.start.back());
  const auto area = static_cast<std::size_t>(B * B);
  out.column.resize(blocks);
  out.value.resize(blocks * area);
  work.next.assign(out.start.begin(), out.start.end() - 1);
  work.seen.assign(block_rows, -1);
  if (places && (sizes || out.value.size() > UINT32_MAX)) {
    places->clear();
    places = nullptr;
  }
  if (places) places->resize(static_cast<std::size_t>(entries));
  for (Eigen::Index j = 0; j < A.cols(); ++j) {
    const auto J = static_cast<int>(j / B);
    for (int k = outer[j]; k < outer[j] + size(j); ++k) {
      const auto I = static_cast<std::size_t>(row[k] / B);
      if (work.seen[I] != J) {
        work.seen[I] = J;
        const auto at = static_cast<std::size_t>(work.next[I]++);
        out.column[at] = J;
        std::fill_n(out.value.data() + at * area, area, 0.0);
      }
      const auto at = static_cast<std::size_t>(work.next[I] - 1);
      const std::size_t place = at * area + static_cast<std::size_t>(B * (j % B) + row[k] % B);
      out.value[place] = value[k];
      if (places) (*places)[static_cast<std::size_t>(k)] = static_cast<std::uint32_t>(place);
    }
  }
  return entries;
}

namespace {

// C = A B with blocks of N x N (N = 0: of A.block, known at run time only)
template <int N>
void multiply_by(const BlockRows& A, const BlockRows& B, BlockRows& C, BlockProductWork& work) {
  const Eigen::Index n = N > 0 ? N : A.block, area = n * n;
  C.block = A.block;
  C.block_rows = A.block_rows;
  C.block_cols = B.block_cols;
  C.start.resize(static_cast<std::size_t>(A.block_rows) + 1);
  C.start[0] = 0;
  C.column.clear();
  C.value.clear();
  work.place.assign(static_cast<std::size_t>(B.block_cols), -1);
  std::vector<int>& place = work.place;
  std::vector<int>& columns = work.columns;
  for (Eigen::Index I = 0; I < A.block_rows; ++I) {
    columns.clear();
    for (int k = A.start[I]; k < A.start[I + 1]; ++k) {
      const double* a = A.at(k);
      const int J = A.column[k];
      for (int m = B.start[J]; m < B.start[J + 1]; ++m) {
        const int L = B.column[m];
        if (place[L] < 0) {
          place[L] = static_cast<int>(columns.size());
          columns.push_back(L);
          work.sum.resize(columns.size() * static_cast<std::size_t>(area));
          std::fill_n(work.sum.end() - area, area, 0.0);
        }
        // c += a b, by columns: c(r, q) += sum_s a(r, s) b(s, q)
        double* c = work.sum.data() + area * place[L];
        const double* b = B.at(m);
        for (Eigen::Index q = 0; q < n; ++q)
          for (Eigen::Index s = 0; s < n; ++s)
            for (Eigen::Index r = 0; r < n; ++r) c[n * q + r] += a[n * s + r] * b[n * q + s];
      }
    }
    std::sort(columns.begin(), columns.end());
    for (const int L : columns) {
      const double* c = work.sum.data() + area * place[L];
      place[L] = -1;
      if (std::all_of(c, c + area, [](double x) { return x == 0.0; })) continue;
      C.column.push_back(L);
      C.value.insert(C.value.end(), c, c + area);
    }
    C.start[I + 1] = static_cast<int>(C.column.size());
  }
}

}  // namespace

void multiply(const BlockRows& A, const BlockRows& B, BlockRows& C, BlockProductWork& work) {
  assert(A.block == B.block && A.block_cols == B.block_rows && &C != &A && &C != &B);
  switch (A.block) {  // the particles' blocks with their sizes known to the compiler
    case 1:
      return multiply_by<1>(A, B, C, work);
    case 2:
      return multiply_by<2>(A, B, C, work);
    case 3:
      return multiply_by<3>(A, B, C, work);
    default:
      return multiply_by<0>(A, B, C, work);
  }
}

void transpose(const BlockRows& A, BlockRows& T) {
  assert(&T != &A);
  const Eigen::Index n = A.block, area = n * n;
  T.block = n;
  T.block_rows = A.block_cols;
  T.block_cols = A.block_rows;
  // Counts of each block column into start[L + 1]; placing a block in row L
  // of T advances start[L] to the next row's start, which the shift undoes
  T.start.assign(static_cast<std::size_t>(T.block_rows) + 1, 0);
  for (const int L : A.column) ++T.start[static_cast<std::size_t>(L) + 1];
  for (std::size_t L = 0; L + 1 < T.start.size(); ++L) T.start[L + 1] += T.start[L];
  T.column.resize(A.column.size());
  T.value.resize(A.value.size());
  for (Eigen::Index I = 0; I < A.block_rows; ++I)
    for (int k = A.start[I]; k < A.start[I + 1]; ++k) {
      const auto at = static_cast<std::size_t>(T.start[static_cast<std::size_t>(A.column[k])]++);
      T.column[at] = static_cast<int>(I);
      const double* a = A.at(k);
      double* t = T.value.data() + area * static_cast<Eigen::Index>(at);
      for (Eigen::Index q = 0; q < n; ++q)
        for (Eigen::Index r = 0; r < n; ++r) t[n * q + r] = a[n * r + q];
    }
  for (std::size_t L = T.start.size() - 1; L > 0; --L) T.start[L] = T.start[L - 1];
  T.start[0] = 0;
}

void to_dense(const BlockRows& A, Eigen::MatrixXd& dense) {
  const Eigen::Index n = A.block;
  dense.setZero(A.rows(), A.cols());
  for (Eigen::Index I = 0; I < A.block_rows; ++I)
    for (int k = A.start[I]; k < A.start[I + 1]; ++k)
      dense.block(n * I, n * A.column[k], n, n) = Eigen::Map<const Eigen::MatrixXd>(A.at(k), n, n);
}

Eigen::MatrixXd to_dense(const BlockRows& A) {
  Eigen::MatrixXd dense;
  to_dense(A, dense);
  return dense;
}

}  // namespace stepwise
