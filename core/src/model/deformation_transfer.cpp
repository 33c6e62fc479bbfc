#include "mien/model/deformation_transfer.hpp"

#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

#include "mien/base/error.hpp"

namespace mien {
namespace {

// [e1 e2 n] of Sumner & Popović: two edges and the scaled normal standing in for a fourth vertex.
Eigen::Matrix3d frame_of(const Eigen::Matrix3Xd& mesh, const Eigen::Vector3i& tri) {
  const Eigen::Vector3d e1 = mesh.col(tri(1)) - mesh.col(tri(0));
  const Eigen::Vector3d e2 = mesh.col(tri(2)) - mesh.col(tri(0));
  const Eigen::Vector3d cross = e1.cross(e2);
  Eigen::Matrix3d frame;
  frame << e1, e2, cross / std::sqrt(cross.norm());
  return frame;
}

}  // namespace

struct DeformationTransfer::Solver {
  Eigen::Matrix3Xd source_neutral;
  Eigen::Matrix3Xd target_neutral;
  Eigen::Matrix3Xi triangles;
  std::vector<int> anchors;
  std::vector<Eigen::Matrix3d> source_frame_inverse;  // [e1 e2 n]^-1 of the source neutral
  Eigen::SparseMatrix<double> gradient;               // G: 3 rows per triangle, N columns
  Eigen::VectorXd weights;                            // area per gradient row
  double anchor_weight = 0;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> factor;
};

DeformationTransfer::DeformationTransfer(const Eigen::Matrix3Xd& source_neutral,
                                         const Eigen::Matrix3Xd& target_neutral,
                                         const Eigen::Matrix3Xi& triangles,
                                         const std::vector<int>& anchors)
    : solver_(std::make_unique<Solver>()) {
  Solver& s = *solver_;
  s.source_neutral = source_neutral;
  s.target_neutral = target_neutral;
  s.triangles = triangles;
  s.anchors = anchors;
  const Eigen::Index n = target_neutral.cols(), m = triangles.cols();
  if (source_neutral.cols() != n)
    throw Error({{}, {}, "deformation transfer"}, "source and target differ in size");
  if (anchors.empty())
    throw Error({{}, {}, "deformation transfer"}, "needs at least one anchor vertex");

  std::vector<Eigen::Triplet<double>> entries;
  entries.reserve(9 * m);
  s.weights.resize(3 * m);
  s.source_frame_inverse.resize(m);
  double total_area = 0;
  for (Eigen::Index j = 0; j < m; ++j) {
    const Eigen::Vector3i tri = triangles.col(j);
    s.source_frame_inverse[j] = frame_of(source_neutral, tri).inverse();
    Eigen::Matrix<double, 3, 2> edges;
    edges << target_neutral.col(tri(1)) - target_neutral.col(tri(0)),
        target_neutral.col(tri(2)) - target_neutral.col(tri(0));
    const double area = 0.5 * edges.col(0).cross(edges.col(1)).norm();
    // E^+ = (EᵀE)^-1 Eᵀ (2 × 3). Row c of the gradient: Σ_k (x_{k+1} − x_0) E^+(k, c).
    const Eigen::Matrix<double, 2, 3> pseudo_inverse =
        (edges.transpose() * edges).inverse() * edges.transpose();
    for (int c = 0; c < 3; ++c) {
      const Eigen::Index row = 3 * j + c;
      entries.emplace_back(row, tri(0), -pseudo_inverse(0, c) - pseudo_inverse(1, c));
      entries.emplace_back(row, tri(1), pseudo_inverse(0, c));
      entries.emplace_back(row, tri(2), pseudo_inverse(1, c));
      s.weights(row) = area;
    }
    total_area += area;
  }
  s.gradient.resize(3 * m, n);
  s.gradient.setFromTriplets(entries.begin(), entries.end());

  // Anchors pull as strongly as an average triangle's gradient term: enough to fix the
  // translation (the gradient term's null space) without fighting the gradients.
  s.anchor_weight = total_area / static_cast<double>(m);
  Eigen::SparseMatrix<double> normal = s.gradient.transpose() * s.weights.asDiagonal() * s.gradient;
  for (int a : anchors) normal.coeffRef(a, a) += s.anchor_weight;
  s.factor.compute(normal);
  if (s.factor.info() != Eigen::Success)
    throw Error({{}, {}, "deformation transfer"},
                "the target mesh's system is not positive definite");
}

DeformationTransfer::~DeformationTransfer() = default;

Eigen::Matrix3Xd DeformationTransfer::transfer(const Eigen::Matrix3Xd& source_deformed) const {
  const Solver& s = *solver_;
  const Eigen::Index n = s.target_neutral.cols(), m = s.triangles.cols();
  // Right-hand side: the source gradients Q_j, one column per coordinate (row of Q).
  Eigen::MatrixXd targets(3 * m, 3);
  for (Eigen::Index j = 0; j < m; ++j) {
    const Eigen::Matrix3d q =
        frame_of(source_deformed, s.triangles.col(j)) * s.source_frame_inverse[j];
    for (int c = 0; c < 3; ++c) targets.row(3 * j + c) = q.col(c).transpose();
  }
  Eigen::MatrixXd rhs = s.gradient.transpose() * (s.weights.asDiagonal() * targets);
  for (int a : s.anchors) {
    const Eigen::Vector3d goal =
        s.target_neutral.col(a) + source_deformed.col(a) - s.source_neutral.col(a);
    rhs.row(a) += s.anchor_weight * goal.transpose();
  }
  const Eigen::MatrixXd solution = s.factor.solve(rhs);  // N × 3
  Eigen::Matrix3Xd deformed(3, n);
  deformed = solution.transpose();
  return deformed;
}

}  // namespace mien
