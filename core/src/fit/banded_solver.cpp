#include "mien/fit/banded_solver.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Dense>

#include "mien/base/error.hpp"

namespace mien {

BlockBandedMatrix::BlockBandedMatrix(int blocks, int block_size, int bandwidth)
    : blocks_(blocks),
      block_size_(block_size),
      bandwidth_(bandwidth),
      lower_(static_cast<size_t>(blocks) * (bandwidth + 1),
             Eigen::MatrixXd::Zero(block_size, block_size)) {}

Eigen::MatrixXd& BlockBandedMatrix::block(int row, int column) {
  return lower_[static_cast<size_t>(row) * (bandwidth_ + 1) + (row - column)];
}
const Eigen::MatrixXd& BlockBandedMatrix::block(int row, int column) const {
  return lower_[static_cast<size_t>(row) * (bandwidth_ + 1) + (row - column)];
}

void BlockBandedMatrix::add_identity(int row, int column, double value) {
  block(row, column).diagonal().array() += value;
}

void BlockBandedMatrix::set_zero() {
  for (Eigen::MatrixXd& block : lower_) block.setZero();
}

Eigen::MatrixXd BlockBandedMatrix::dense() const {
  const int n = block_size_;
  Eigen::MatrixXd full = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(blocks_) * n,
                                               static_cast<Eigen::Index>(blocks_) * n);
  for (int row = 0; row < blocks_; ++row)
    for (int column = std::max(0, row - bandwidth_); column <= row; ++column) {
      if (row == column) {
        full.block(row * n, row * n, n, n) =
            block(row, row).selfadjointView<Eigen::Lower>().toDenseMatrix();
        continue;
      }
      full.block(row * n, column * n, n, n) = block(row, column);
      full.block(column * n, row * n, n, n) = block(row, column).transpose();
    }
  return full;
}

BlockBandedCholesky::BlockBandedCholesky(const BlockBandedMatrix& a)
    : BlockBandedCholesky(a, 1.0) {}

BlockBandedCholesky::BlockBandedCholesky(const BlockBandedMatrix& a, double diagonal_factor) {
  factorize(a, diagonal_factor);
}

void BlockBandedCholesky::factorize(const BlockBandedMatrix& a, double diagonal_factor) {
  if (l_.blocks() != a.blocks() || l_.block_size() != a.block_size() ||
      l_.bandwidth() != a.bandwidth())
    l_ = BlockBandedMatrix(a.blocks(), a.block_size(), a.bandwidth());
  const int blocks = a.blocks(), w = a.bandwidth();
  for (int i = 0; i < blocks; ++i) {
    for (int j = std::max(0, i - w); j < i; ++j) {
      // L(i,j) = (A(i,j) − Σ_k L(i,k) L(j,k)ᵀ) L(j,j)^-ᵀ, k over the band both rows share.
      Eigen::MatrixXd& s = l_.block(i, j);
      s = a.block(i, j);
      for (int k = std::max(0, i - w); k < j; ++k)
        s.noalias() -= l_.block(i, k) * l_.block(j, k).transpose();
      l_.block(j, j).triangularView<Eigen::Lower>().transpose().solveInPlace<Eigen::OnTheRight>(s);
    }
    // L(i,i) L(i,i)ᵀ = A(i,i) − Σ_k L(i,k) L(i,k)ᵀ: only the lower triangle is formed
    // (half the flops of the full products) and factorised in place.
    Eigen::MatrixXd& s = l_.block(i, i);
    s = a.block(i, i);
    s.diagonal() *= diagonal_factor;
    for (int k = std::max(0, i - w); k < i; ++k)
      s.selfadjointView<Eigen::Lower>().rankUpdate(l_.block(i, k), -1.0);
    Eigen::LLT<Eigen::Ref<Eigen::MatrixXd>> in_place(s);
    if (in_place.info() != Eigen::Success)
      throw Error({{}, i, "banded solve"}, "the system is not positive definite at this block");
  }
}

Eigen::VectorXd BlockBandedCholesky::solve(const Eigen::VectorXd& b) const {
  Eigen::VectorXd x = b;
  solve_in_place(x);
  return x;
}

Eigen::MatrixXd BlockBandedCholesky::solve(const Eigen::MatrixXd& b) const {
  Eigen::MatrixXd x = b;
  solve_in_place(x);
  return x;
}

void BlockBandedCholesky::solve_in_place(Eigen::Ref<Eigen::MatrixXd> x) const {
  forward_in_place(x);
  backward_in_place(x);
}

namespace {

// B ← L⁻¹ B, block row by block row, for either storage order of B.
template <typename Rhs>
void forward_substitution(const BlockBandedMatrix& l, Rhs& x) {
  const int blocks = l.blocks(), n = l.block_size(), w = l.bandwidth();
  const auto rows = [&](int i) { return x.middleRows(static_cast<Eigen::Index>(i) * n, n); };
  for (int i = 0; i < blocks; ++i) {
    auto xi = rows(i);
    for (int k = std::max(0, i - w); k < i; ++k) xi.noalias() -= l.block(i, k) * rows(k);
    l.block(i, i).triangularView<Eigen::Lower>().solveInPlace(xi);
  }
}

}  // namespace

void BlockBandedCholesky::forward_in_place(Eigen::Ref<Eigen::MatrixXd> x) const {
  forward_substitution(l_, x);
}

void BlockBandedCholesky::forward_in_place(Eigen::Ref<RowMajorMatrix> x) const {
  forward_substitution(l_, x);
}

void BlockBandedCholesky::backward_in_place(Eigen::Ref<Eigen::MatrixXd> x) const {
  const int blocks = l_.blocks(), n = l_.block_size(), w = l_.bandwidth();
  const auto rows = [&](int i) { return x.middleRows(static_cast<Eigen::Index>(i) * n, n); };
  for (int i = blocks - 1; i >= 0; --i) {
    auto xi = rows(i);
    for (int k = i + 1; k <= std::min(blocks - 1, i + w); ++k)
      xi.noalias() -= l_.block(k, i).transpose() * rows(k);
    l_.block(i, i).triangularView<Eigen::Lower>().transpose().solveInPlace(xi);
  }
}

Eigen::VectorXd solve_block_banded(const BlockBandedMatrix& a, const Eigen::VectorXd& b) {
  return BlockBandedCholesky(a).solve(b);
}

}  // namespace mien
