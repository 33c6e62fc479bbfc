#include "mien/model/hosvd.hpp"

#include <Eigen/Eigenvalues>

#include "mien/base/error.hpp"

namespace mien {
namespace {

using RowMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// Eigenvectors of a symmetric Gram matrix, by descending eigenvalue.
void descending_eigen(const Eigen::MatrixXd& gram, Eigen::MatrixXd& vectors,
                      Eigen::VectorXd& values) {
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver(gram);
  vectors = solver.eigenvectors().rowwise().reverse();
  values = solver.eigenvalues().reverse().cwiseMax(0.0);
}

}  // namespace

Hosvd truncated_hosvd(const Tensor3& data, int keep2, int keep3) {
  if (keep2 < 1 || keep2 > data.n2 || keep3 < 1 || keep3 > data.n3)
    throw Error({{}, {}, "hosvd"}, "cannot keep " + std::to_string(keep2) + " × " +
                                       std::to_string(keep3) + " modes of a " +
                                       std::to_string(data.n2) + " × " + std::to_string(data.n3) +
                                       " tensor");
  // Gram matrices of the mode-2 and mode-3 unfoldings, accumulated slab by slab.
  Eigen::MatrixXd gram2 = Eigen::MatrixXd::Zero(data.n2, data.n2);
  Eigen::MatrixXd gram3 = Eigen::MatrixXd::Zero(data.n3, data.n3);
  for (int a = 0; a < data.n1; ++a) {
    Eigen::Map<const RowMatrix> slab(
        data.values.data() + static_cast<size_t>(a) * data.n2 * data.n3, data.n2, data.n3);
    gram2.noalias() += slab * slab.transpose();
    gram3.noalias() += slab.transpose() * slab;
  }
  Hosvd result;
  Eigen::MatrixXd v2, v3;
  descending_eigen(gram2, v2, result.energy2);
  descending_eigen(gram3, v3, result.energy3);
  result.u2 = v2.leftCols(keep2);
  result.u3 = v3.leftCols(keep3);

  result.core = {data.n1, keep2, keep3, {}};
  result.core.values.resize(static_cast<size_t>(data.n1) * keep2 * keep3);
  for (int a = 0; a < data.n1; ++a) {
    Eigen::Map<const RowMatrix> slab(
        data.values.data() + static_cast<size_t>(a) * data.n2 * data.n3, data.n2, data.n3);
    Eigen::Map<RowMatrix> out(result.core.values.data() + static_cast<size_t>(a) * keep2 * keep3,
                              keep2, keep3);
    out.noalias() = result.u2.transpose() * slab * result.u3;
  }
  return result;
}

}  // namespace mien
