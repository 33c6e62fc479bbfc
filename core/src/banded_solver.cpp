#include "mien/banded_solver.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Dense>

#include "mien/error.hpp"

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

Eigen::MatrixXd BlockBandedMatrix::dense() const {
  const int n = block_size_;
  Eigen::MatrixXd full = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(blocks_) * n,
                                               static_cast<Eigen::Index>(blocks_) * n);
  for (int row = 0; row < blocks_; ++row)
    for (int column = std::max(0, row - bandwidth_); column <= row; ++column) {
      full.block(row * n, column * n, n, n) = block(row, column);
      if (row != column) full.block(column * n, row * n, n, n) = block(row, column).transpose();
    }
  return full;
}

BlockBandedCholesky::BlockBandedCholesky(const BlockBandedMatrix& a)
    : BlockBandedCholesky(a, 1.0) {}

BlockBandedCholesky::BlockBandedCholesky(const BlockBandedMatrix& a, double diagonal_factor)
    : l_(a.blocks(), a.block_size(), a.bandwidth()), diagonal_(a.blocks()) {
  const int blocks = a.blocks(), w = a.bandwidth();
  for (int i = 0; i < blocks; ++i) {
    for (int j = std::max(0, i - w); j < i; ++j) {
      // L(i,j) = (A(i,j) − Σ_k L(i,k) L(j,k)ᵀ) L(j,j)^-ᵀ, k over the band both rows share.
      Eigen::MatrixXd s = a.block(i, j);
      for (int k = std::max(0, i - w); k < j; ++k)
        s.noalias() -= l_.block(i, k) * l_.block(j, k).transpose();
      // Solve X L(j,j)ᵀ = s  <=>  L(j,j) Xᵀ = sᵀ.
      l_.block(i, j) = diagonal_[j].matrixL().solve(s.transpose()).transpose();
    }
    Eigen::MatrixXd s = a.block(i, i);
    s.diagonal() *= diagonal_factor;
    for (int k = std::max(0, i - w); k < i; ++k)
      s.noalias() -= l_.block(i, k) * l_.block(i, k).transpose();
    diagonal_[i].compute(s);
    if (diagonal_[i].info() != Eigen::Success)
      throw Error({{}, i, "banded solve"}, "the system is not positive definite at this block");
  }
}

Eigen::VectorXd BlockBandedCholesky::solve(const Eigen::VectorXd& b) const {
  return solve(Eigen::MatrixXd(b)).col(0);
}

Eigen::MatrixXd BlockBandedCholesky::solve(const Eigen::MatrixXd& b) const {
  const int blocks = l_.blocks(), n = l_.block_size(), w = l_.bandwidth();
  const auto rows = [n](int i) { return static_cast<Eigen::Index>(i) * n; };
  // Forward: L Y = B. Backward: Lᵀ X = Y.
  Eigen::MatrixXd y(b.rows(), b.cols());
  for (int i = 0; i < blocks; ++i) {
    Eigen::MatrixXd s = b.middleRows(rows(i), n);
    for (int k = std::max(0, i - w); k < i; ++k)
      s.noalias() -= l_.block(i, k) * y.middleRows(rows(k), n);
    y.middleRows(rows(i), n) = diagonal_[i].matrixL().solve(s);
  }
  Eigen::MatrixXd x(b.rows(), b.cols());
  for (int i = blocks - 1; i >= 0; --i) {
    Eigen::MatrixXd s = y.middleRows(rows(i), n);
    for (int k = i + 1; k <= std::min(blocks - 1, i + w); ++k)
      s.noalias() -= l_.block(k, i).transpose() * x.middleRows(rows(k), n);
    x.middleRows(rows(i), n) = diagonal_[i].matrixU().solve(s);
  }
  return x;
}

Eigen::VectorXd solve_block_banded(const BlockBandedMatrix& a, const Eigen::VectorXd& b) {
  return BlockBandedCholesky(a).solve(b);
}

}  // namespace mien
