#include "block_cholesky.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Dense>
#include <Eigen/OrderingMethods>
#include <algorithm>
#include <cassert>
#include <cmath>
#include <tuple>

namespace stepwise {

namespace {

// The pattern of row k of L: the blocks reached from A's column k (blocks
// i < k) up the elimination tree, left in stack[top, blocks) in topological
// order (cs_ereach).  mark[i] == k: reached.
int row_pattern(int k, const std::vector<int>& a_start, const std::vector<int>& a_row,
                const std::vector<int>& parent, std::vector<int>& stack, std::vector<int>& mark) {
  int top = static_cast<int>(stack.size());
  mark[static_cast<std::size_t>(k)] = k;
  for (int p = a_start[static_cast<std::size_t>(k)]; p < a_start[static_cast<std::size_t>(k) + 1];
       ++p) {
    int i = a_row[static_cast<std::size_t>(p)];
    int length = 0;
    for (; mark[static_cast<std::size_t>(i)] != k; i = parent[static_cast<std::size_t>(i)]) {
      stack[static_cast<std::size_t>(length++)] = i;
      mark[static_cast<std::size_t>(i)] = k;
    }
    while (length > 0)
      stack[static_cast<std::size_t>(--top)] = stack[static_cast<std::size_t>(--length)];
  }
  return top;
}

}  // namespace

bool BlockCholesky::analyze(const Matrix& M, int B) {
  B_ = 0;
  factored_ = false;
  const Eigen::Index n = M.rows();
  if (B < 1 || B > 3 || n == 0 || n % B != 0 || M.cols() != n || !M.isCompressed()) return false;
  const Eigen::Index nb = n / B;
  const auto blocks = static_cast<std::size_t>(nb);

  // Order the block graph by approximate minimum degree: old_of_[k] is the
  // block at position k (Eigen's ordering gives P^-1, as SimplicialLLT uses it)
  std::vector<Eigen::Triplet<double>> links;
  links.reserve(static_cast<std::size_t>(M.nonZeros()));
  for (Eigen::Index c = 0; c < n; ++c)
    for (Matrix::InnerIterator it(M, c); it; ++it)
      links.emplace_back(static_cast<int>(it.row() / B), static_cast<int>(c / B), 1.0);
  Matrix graph(nb, nb);
  graph.setFromTriplets(links.begin(), links.end());
  Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int> order;
  Eigen::AMDOrdering<int>()(graph, order);
  old_of_.assign(order.indices().data(), order.indices().data() + nb);
  std::vector<int> new_of(blocks);
  for (std::size_t k = 0; k < blocks; ++k)
    new_of[static_cast<std::size_t>(old_of_[k])] = static_cast<int>(k);

  // A's upper blocks (i <= k in the order) by column, and where each of
  // their B^2 entries sits in M's values
  std::vector<std::tuple<int, int, int, Eigen::Index>> entries;  // k, i, place in the block, slot
  entries.reserve(static_cast<std::size_t>(M.nonZeros()));
  for (Eigen::Index c = 0; c < n; ++c)
    for (Eigen::Index p = M.outerIndexPtr()[c]; p < M.outerIndexPtr()[c + 1]; ++p) {
      const Eigen::Index r = M.innerIndexPtr()[p];
      const int i = new_of[static_cast<std::size_t>(r / B)],
                k = new_of[static_cast<std::size_t>(c / B)];
      if (i <= k) entries.emplace_back(k, i, static_cast<int>((c % B) * B + r % B), p);
    }
  std::sort(entries.begin(), entries.end());
  a_start_.assign(blocks + 1, 0);
  a_row_.clear();
  a_slot_.clear();
  for (std::size_t e = 0; e < entries.size(); ++e) {
    const auto [k, i, place, slot] = entries[e];
    if (e == 0 || std::get<0>(entries[e - 1]) != k || std::get<1>(entries[e - 1]) != i) {
      a_row_.push_back(i);
      a_slot_.insert(a_slot_.end(), static_cast<std::size_t>(B * B), -1);
      ++a_start_[static_cast<std::size_t>(k) + 1];
    }
    a_slot_[a_slot_.size() - static_cast<std::size_t>(B * B) + static_cast<std::size_t>(place)] =
        slot;
  }
  for (std::size_t k = 0; k < blocks; ++k) a_start_[k + 1] += a_start_[k];

  // The elimination tree of the ordered block graph (Davis, cs_etree)
  parent_.assign(blocks, -1);
  std::vector<int> ancestor(blocks, -1);
  for (int k = 0; k < static_cast<int>(nb); ++k)
    for (int p = a_start_[static_cast<std::size_t>(k)];
         p < a_start_[static_cast<std::size_t>(k) + 1]; ++p)
      for (int i = a_row_[static_cast<std::size_t>(p)], next = 0; i != -1 && i < k; i = next) {
        next = ancestor[static_cast<std::size_t>(i)];
        ancestor[static_cast<std::size_t>(i)] = k;
        if (next == -1) parent_[static_cast<std::size_t>(i)] = k;
      }

  // L's pattern, column by column, the diagonal block first: row k's blocks
  // are its reach
  stack_.assign(blocks, 0);
  mark_.assign(blocks, -1);
  std::vector<int> count(blocks, 1);
  for (int k = 0; k < static_cast<int>(nb); ++k)
    for (int t = row_pattern(k, a_start_, a_row_, parent_, stack_, mark_); t < static_cast<int>(nb);
         ++t)
      ++count[static_cast<std::size_t>(stack_[static_cast<std::size_t>(t)])];
  l_start_.assign(blocks + 1, 0);
  for (std::size_t k = 0; k < blocks; ++k) l_start_[k + 1] = l_start_[k] + count[k];
  l_row_.assign(static_cast<std::size_t>(l_start_[blocks]), 0);
  next_.assign(l_start_.begin(), l_start_.end() - 1);
  std::fill(mark_.begin(), mark_.end(), -1);
  for (int k = 0; k < static_cast<int>(nb); ++k) {
    for (int t = row_pattern(k, a_start_, a_row_, parent_, stack_, mark_); t < static_cast<int>(nb);
         ++t) {
      const auto i = static_cast<std::size_t>(stack_[static_cast<std::size_t>(t)]);
      l_row_[static_cast<std::size_t>(next_[i]++)] = k;
    }
    l_row_[static_cast<std::size_t>(next_[static_cast<std::size_t>(k)]++)] = k;
  }
  l_values_.assign(l_row_.size() * static_cast<std::size_t>(B * B), 0.0);
  l_inverse_.assign(blocks * static_cast<std::size_t>(B * B), 0.0);
  x_.assign(blocks * static_cast<std::size_t>(B * B), 0.0);
  w_.assign(static_cast<std::size_t>(n), 0.0);
  nonzeros_ = M.nonZeros();
  blocks_ = nb;
  B_ = B;
  return true;
}

bool BlockCholesky::factorize(const Matrix& M) {
  factored_ = false;
  if (M.rows() != blocks_ * B_ || M.nonZeros() != nonzeros_ || !M.isCompressed()) return false;
  if (B_ == 1) factored_ = factorize_blocks<1>(M);
  if (B_ == 2) factored_ = factorize_blocks<2>(M);
  if (B_ == 3) factored_ = factorize_blocks<3>(M);
  return factored_;
}

template <int B>
bool BlockCholesky::factorize_blocks(const Matrix& M) {
  using Block = Eigen::Matrix<double, B, B>;
  const auto nb = static_cast<int>(blocks_);
  const double* a = M.valuePtr();
  const auto at = [](std::vector<double>& values, std::size_t block) {
    return Eigen::Map<Block>(values.data() + block * B * B);
  };
  std::fill(x_.begin(), x_.end(), 0.0);
  std::fill(mark_.begin(), mark_.end(), -1);
  for (std::size_t k = 0; k < static_cast<std::size_t>(nb); ++k) next_[k] = l_start_[k];
  for (int k = 0; k < nb; ++k) {
    const int top = row_pattern(k, a_start_, a_row_, parent_, stack_, mark_);
    // X_i = A_ik^T for A's blocks of column k
    for (int p = a_start_[static_cast<std::size_t>(k)];
         p < a_start_[static_cast<std::size_t>(k) + 1]; ++p) {
      auto X = at(x_, static_cast<std::size_t>(a_row_[static_cast<std::size_t>(p)]));
      const Eigen::Index* slot = a_slot_.data() + static_cast<std::size_t>(p) * B * B;
      for (int c = 0; c < B; ++c)
        for (int r = 0; r < B; ++r) X(c, r) = slot[c * B + r] < 0 ? 0.0 : a[slot[c * B + r]];
    }
    auto Xk = at(x_, static_cast<std::size_t>(k));
    Block D = Xk;
    Xk.setZero();
    for (int t = top; t < nb; ++t) {
      const auto i = static_cast<std::size_t>(stack_[static_cast<std::size_t>(t)]);
      auto Xi = at(x_, i);
      // L_ki = X_i L_ii^-T
      const Block Lki = Xi * at(l_inverse_, i).transpose();
      Xi.setZero();
      // X_r -= L_ki L_ri^T for the blocks of column i above row k
      for (int p = l_start_[i] + 1; p < next_[i]; ++p)
        at(x_, static_cast<std::size_t>(l_row_[static_cast<std::size_t>(p)])).noalias() -=
            Lki * at(l_values_, static_cast<std::size_t>(p)).transpose();
      D.noalias() -= Lki * Lki.transpose();
      at(l_values_, static_cast<std::size_t>(next_[i]++)) = Lki;
    }
    // L_kk = chol(D): a pivot <= 0 or not finite says M is not definite
    const Eigen::LLT<Block> pivot(D);
    const Block Lkk = pivot.matrixL();
    if (pivot.info() != Eigen::Success || !Lkk.allFinite()) return false;
    at(l_values_, static_cast<std::size_t>(next_[static_cast<std::size_t>(k)]++)) = Lkk;
    // L_kk^-1 by forward substitution on I (a triangular block's inverse is
    // as accurate as the substitution it replaces: Higham, "Accuracy and
    // Stability of Numerical Algorithms", 2nd ed., section 14.2)
    at(l_inverse_, static_cast<std::size_t>(k)) =
        Lkk.template triangularView<Eigen::Lower>().solve(Block::Identity());
  }
  return true;
}

void BlockCholesky::solve(const Eigen::VectorXd& b, Eigen::VectorXd& x) const {
  assert(factored_ && b.size() == blocks_ * B_);
  if (B_ == 1) solve_blocks<1>(b, x);
  if (B_ == 2) solve_blocks<2>(b, x);
  if (B_ == 3) solve_blocks<3>(b, x);
}

template <int B>
void BlockCholesky::solve_blocks(const Eigen::VectorXd& b, Eigen::VectorXd& x) const {
  using Vector = Eigen::Matrix<double, B, 1>;
  using Block = Eigen::Matrix<double, B, B>;
  const auto nb = static_cast<std::size_t>(blocks_);
  const auto part = [this](std::size_t block) { return Eigen::Map<Vector>(w_.data() + block * B); };
  const auto L = [this](int p) {
    return Eigen::Map<const Block>(l_values_.data() + static_cast<std::size_t>(p) * B * B);
  };
  const auto inverse = [this](std::size_t j) {
    return Eigen::Map<const Block>(l_inverse_.data() + j * B * B);
  };
  // y = P b
  for (std::size_t k = 0; k < nb; ++k) part(k) = b.segment<B>(old_of_[k] * B);
  // L z = y, column by column
  for (std::size_t j = 0; j < nb; ++j) {
    auto zj = part(j);
    zj = inverse(j) * zj;
    for (int p = l_start_[j] + 1; p < l_start_[j + 1]; ++p)
      part(static_cast<std::size_t>(l_row_[static_cast<std::size_t>(p)])).noalias() -= L(p) * zj;
  }
  // L^T w = z, backwards
  for (std::size_t j = nb; j-- > 0;) {
    auto wj = part(j);
    for (int p = l_start_[j] + 1; p < l_start_[j + 1]; ++p)
      wj.noalias() -=
          L(p).transpose() * part(static_cast<std::size_t>(l_row_[static_cast<std::size_t>(p)]));
    wj = inverse(j).transpose() * wj;
  }
  // x = P^T w
  x.resize(blocks_ * B);
  for (std::size_t k = 0; k < nb; ++k) x.segment<B>(old_of_[k] * B) = part(k);
}

}  // namespace stepwise
