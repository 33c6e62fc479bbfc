#include "mien/review/trajectory_pca.hpp"

#include <Eigen/Eigenvalues>

#include "mien/base/error.hpp"

namespace mien {

Eigen::MatrixXd principal_coordinates(const std::vector<Eigen::VectorXd>& trajectory,
                                      int components) {
  if (trajectory.empty()) throw Error({{}, {}, "trajectory"}, "is empty");
  const Eigen::Index dimension = trajectory.front().size();
  Eigen::MatrixXd points(static_cast<Eigen::Index>(trajectory.size()), dimension);
  for (size_t t = 0; t < trajectory.size(); ++t)
    points.row(static_cast<Eigen::Index>(t)) = trajectory[t].transpose();
  const Eigen::MatrixXd centred = points.rowwise() - points.colwise().mean();
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver(centred.transpose() * centred);
  const int k = std::min<int>(components, static_cast<int>(dimension));
  // Eigenvalues ascend: the last k eigenvectors are the principal axes, largest last.
  Eigen::MatrixXd axes = solver.eigenvectors().rightCols(k).rowwise().reverse();
  Eigen::MatrixXd coordinates = Eigen::MatrixXd::Zero(points.rows(), components);
  coordinates.leftCols(k) = centred * axes;
  return coordinates;
}

}  // namespace mien
