#pragma once
// The 5-point Laplacian on an N x N grid (Dirichlet boundary), the linear
// solvers' test matrix: condition number ~ (4/pi^2) N^2, so Jacobi-
// preconditioned Krylov needs ~N iterations, while a multigrid cycle reduces
// the error by a factor independent of N.

#include <Eigen/SparseCore>
#include <vector>

namespace stepwise::testing {

inline Eigen::SparseMatrix<double> laplacian(int N) {
  std::vector<Eigen::Triplet<double>> entries;
  const auto at = [N](int i, int j) { return i * N + j; };
  for (int i = 0; i < N; ++i)
    for (int j = 0; j < N; ++j) {
      entries.emplace_back(at(i, j), at(i, j), 4.0);
      if (i > 0) entries.emplace_back(at(i, j), at(i - 1, j), -1.0);
      if (i + 1 < N) entries.emplace_back(at(i, j), at(i + 1, j), -1.0);
      if (j > 0) entries.emplace_back(at(i, j), at(i, j - 1), -1.0);
      if (j + 1 < N) entries.emplace_back(at(i, j), at(i, j + 1), -1.0);
    }
  Eigen::SparseMatrix<double> A(N * N, N * N);
  A.setFromTriplets(entries.begin(), entries.end());
  return A;
}

// The Laplacian on an N x N grid times a full symmetric positive definite
// 3 x 3 block: every block whole, as a 3D cloth's velocity system
inline Eigen::SparseMatrix<double> laplacian_in_blocks(int N) {
  const Eigen::SparseMatrix<double> L = laplacian(N);
  const double C[3][3] = {{4.0, 1.0, 0.5}, {1.0, 3.0, 0.2}, {0.5, 0.2, 2.0}};
  std::vector<Eigen::Triplet<double>> entries;
  for (Eigen::Index j = 0; j < L.outerSize(); ++j)
    for (Eigen::SparseMatrix<double>::InnerIterator it(L, j); it; ++it)
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c)
          entries.emplace_back(static_cast<int>(3 * it.row() + r), static_cast<int>(3 * j + c),
                               it.value() * C[r][c]);
  Eigen::SparseMatrix<double> A(3 * L.rows(), 3 * L.cols());
  A.setFromTriplets(entries.begin(), entries.end());
  return A;
}

}  // namespace stepwise::testing
