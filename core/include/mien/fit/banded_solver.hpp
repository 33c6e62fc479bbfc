// Block-banded symmetric positive definite systems: T × T blocks of size n × n, non-zero
// only within `bandwidth` blocks of the diagonal. The expression step of the joint fit
// (Eq. 17-23) is one with bandwidth 2: diag(A_t) + λβ I + λ1 H1 + λ2 H2, H2 coupling each
// frame with the two before and after it. A banded block Cholesky factorises it in
// O(T · bandwidth² · n³) time and O(T · bandwidth · n²) memory: linear in the number of
// frames, where the dense TE × TE solve is cubic.
#pragma once

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <vector>

namespace mien {

class BlockBandedMatrix {
 public:
  BlockBandedMatrix(int blocks, int block_size, int bandwidth);

  int blocks() const { return blocks_; }
  int block_size() const { return block_size_; }
  int bandwidth() const { return bandwidth_; }

  // Block (row, column) for column ≤ row ≤ column + bandwidth (the lower band); the upper
  // band is its transpose. Of a diagonal block only the lower triangle is read.
  Eigen::MatrixXd& block(int row, int column);
  const Eigen::MatrixXd& block(int row, int column) const;
  // Adds value · I to diagonal block t, or to off-diagonal block (t + d, t).
  void add_identity(int row, int column, double value);
  // Every block to zero, keeping the storage.
  void set_zero();

  // The same matrix, dense (TE × TE): the test oracle.
  Eigen::MatrixXd dense() const;

 private:
  int blocks_, block_size_, bandwidth_;
  std::vector<Eigen::MatrixXd>
      lower_;  // (bandwidth + 1) blocks per block row: row t holds (t, t−d), d = 0..bandwidth
};

// Banded block Cholesky A = L Lᵀ, L block lower-banded with A's bandwidth; factorised once,
// then any number of right-hand sides. Throws mien::Error if A is not positive definite.
// Refactorising into the same object reuses its storage: the joint fit factorises a system
// of tens of megabytes for every trial step, and fresh pages for each were a tenth of its time.
class BlockBandedCholesky {
 public:
  BlockBandedCholesky() = default;
  explicit BlockBandedCholesky(const BlockBandedMatrix& a);
  // Factorises A with the diagonal of each diagonal block multiplied by `diagonal_factor`
  // (Marquardt's damping, without a copy of A per trial step).
  BlockBandedCholesky(const BlockBandedMatrix& a, double diagonal_factor);
  void factorize(const BlockBandedMatrix& a, double diagonal_factor = 1.0);

  // x with A x = b; `b` and x stacked per block.
  Eigen::VectorXd solve(const Eigen::VectorXd& b) const;
  // X with A X = B for several right-hand sides at once (one pass over the band with
  // matrix-matrix products).
  Eigen::MatrixXd solve(const Eigen::MatrixXd& b) const;
  // The same, overwriting B with X.
  void solve_in_place(Eigen::Ref<Eigen::MatrixXd> b) const;
  // The two halves of a solve: B ← L⁻¹ B and B ← L⁻ᵀ B. (For a Schur complement BᵀA⁻¹B =
  // (L⁻¹B)ᵀ(L⁻¹B), the forward half is all that is needed.)
  void forward_in_place(Eigen::Ref<Eigen::MatrixXd> b) const;
  void backward_in_place(Eigen::Ref<Eigen::MatrixXd> b) const;
  // The forward half for right-hand sides stored row-major, where a block's rows are one
  // contiguous piece of memory. (The joint fit's I + 1 right-hand sides over T frames,
  // column-major, put each block's I + 1 columns T·n apart: a page per column and block.)
  using RowMajorMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  void forward_in_place(Eigen::Ref<RowMajorMatrix> b) const;

 private:
  BlockBandedMatrix l_{0, 0, 0};  // diagonal blocks hold their Cholesky factor (lower)
};

// Solves A x = b once (factorise, then solve).
Eigen::VectorXd solve_block_banded(const BlockBandedMatrix& a, const Eigen::VectorXd& b);

}  // namespace mien
