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

}  // namespace stepwise::testing
