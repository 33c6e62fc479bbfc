// The banded block Cholesky against the dense oracle.
#include "mien/fit/banded_solver.hpp"

#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <random>

#include "mien/base/error.hpp"

namespace mien {
namespace {

BlockBandedMatrix random_spd(int blocks, int n, int bandwidth, unsigned seed) {
  std::mt19937 random(seed);
  std::normal_distribution<double> normal(0, 1);
  BlockBandedMatrix a(blocks, n, bandwidth);
  for (int i = 0; i < blocks; ++i)
    for (int j = std::max(0, i - bandwidth); j <= i; ++j)
      for (int r = 0; r < n; ++r)
        for (int c = 0; c < n; ++c) a.block(i, j)(r, c) = 0.3 * normal(random);
  for (int i = 0; i < blocks; ++i) {
    a.block(i, i) = 0.5 * (a.block(i, i) + a.block(i, i).transpose()).eval();
    a.add_identity(i, i, 2.0 * n * (bandwidth + 1));  // diagonally dominant: SPD
  }
  return a;
}

TEST(BandedSolverTest, EqualsTheDenseOracle) {
  for (const auto& [blocks, n, bandwidth] :
       {std::tuple{40, 7, 2}, std::tuple{25, 3, 1}, std::tuple{10, 5, 0}, std::tuple{1, 4, 2}}) {
    const BlockBandedMatrix a = random_spd(blocks, n, bandwidth, 17u + blocks);
    std::mt19937 random(5);
    std::normal_distribution<double> normal(0, 1);
    Eigen::VectorXd b(blocks * n);
    for (Eigen::Index i = 0; i < b.size(); ++i) b(i) = normal(random);
    const Eigen::VectorXd banded = solve_block_banded(a, b);
    const Eigen::VectorXd dense = a.dense().ldlt().solve(b);
    EXPECT_LT((banded - dense).norm() / dense.norm(), 1e-8)
        << blocks << "x" << n << " bandwidth " << bandwidth;
    EXPECT_LT((a.dense() * banded - b).norm() / b.norm(), 1e-10);
  }
}

TEST(BandedSolverTest, OneFactorisationServesManyRightHandSides) {
  const BlockBandedMatrix a = random_spd(30, 6, 2, 3);
  const BlockBandedCholesky factor(a);
  for (int k = 0; k < 3; ++k) {
    const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(180, -1.0 + k, 2.0 * k);
    EXPECT_LT((a.dense() * factor.solve(b) - b).norm() / b.norm(), 1e-10);
  }
}

TEST(BandedSolverTest, ReadsOnlyTheLowerTriangleOfDiagonalBlocks) {
  const BlockBandedMatrix a = random_spd(12, 5, 2, 21);
  BlockBandedMatrix scribbled = a;
  for (int i = 0; i < scribbled.blocks(); ++i)
    scribbled.block(i, i).triangularView<Eigen::StrictlyUpper>().setConstant(1e6);
  const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(60, -2.0, 3.0);
  EXPECT_LT((solve_block_banded(scribbled, b) - solve_block_banded(a, b)).norm(), 1e-12);
  EXPECT_EQ(scribbled.dense(), a.dense());
}

TEST(BandedSolverTest, RefactorisingReusesTheObjectWithoutStaleState) {
  // The joint fit refactorises one object per trial step, with a new damping each time and,
  // across fits, systems of other sizes.
  const BlockBandedMatrix first = random_spd(20, 4, 2, 31), second = random_spd(20, 4, 2, 32);
  const BlockBandedMatrix other_shape = random_spd(7, 3, 1, 33);
  BlockBandedCholesky factor(first);
  const double damping = 1.7;
  factor.factorize(second, damping);
  Eigen::MatrixXd damped = second.dense();
  damped.diagonal() *= damping;
  Eigen::MatrixXd b(80, 3);
  b.col(0).setLinSpaced(-1.0, 1.0);
  b.col(1).setOnes();
  b.col(2).setLinSpaced(4.0, -3.0);
  Eigen::MatrixXd x = b;
  factor.solve_in_place(x);
  EXPECT_LT((damped * x - b).norm() / b.norm(), 1e-10);
  EXPECT_LT((factor.solve(b) - x).norm(), 1e-12);
  // The forward half alone gives the Schur complement's product: (L⁻¹B)ᵀ(L⁻¹B) = Bᵀ A⁻¹ B.
  Eigen::MatrixXd y = b;
  factor.forward_in_place(y);
  const Eigen::MatrixXd oracle = b.transpose() * damped.ldlt().solve(b);
  EXPECT_LT((y.transpose() * y - oracle).norm() / oracle.norm(), 1e-10);
  // Row-major right-hand sides (the joint fit's border): the same numbers.
  BlockBandedCholesky::RowMajorMatrix row_major = b;
  factor.forward_in_place(row_major);
  EXPECT_LT((Eigen::MatrixXd(row_major) - y).norm() / y.norm(), 1e-14);
  factor.backward_in_place(y);
  EXPECT_LT((y - x).norm() / x.norm(), 1e-12);
  factor.factorize(other_shape);
  const Eigen::VectorXd c = Eigen::VectorXd::LinSpaced(21, 0.5, 1.5);
  EXPECT_LT((other_shape.dense() * factor.solve(c) - c).norm() / c.norm(), 1e-10);
}

TEST(BandedSolverTest, IndefiniteSystemIsRefusedNamingTheBlock) {
  BlockBandedMatrix a = random_spd(5, 2, 1, 9);
  a.block(3, 3) = -Eigen::MatrixXd::Identity(2, 2);
  try {
    solve_block_banded(a, Eigen::VectorXd::Ones(10));
    FAIL();
  } catch (const Error& error) {
    EXPECT_EQ(error.context().frame, 3);
  }
}

}  // namespace
}  // namespace mien
