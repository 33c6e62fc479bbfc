// Deformation transfer (Sumner & Popović, "Deformation Transfer for Triangle Meshes",
// SIGGRAPH 2004): carries the deformation of a source mesh (neutral -> expression) onto a
// target mesh of the same topology (another identity's neutral), triangle by triangle.
//
// Source side: each triangle's deformation gradient Q = [e1' e2' n'] [e1 e2 n]^-1, with the
// fourth vertex n = (e1 × e2) / sqrt|e1 × e2| of the paper, so Q is a full 3 × 3 map.
// Target side: the gradient of an unknown mesh X on triangle j is [x2-x1, x3-x1] E_j^+, with
// E_j the target neutral's edges and E_j^+ their pseudo-inverse; the transfer minimises
//     Σ_j area_j ‖[x2-x1, x3-x1] E_j^+ − Q_j‖²_F + μ Σ_{a ∈ anchors} ‖x_a − (t_a + d_a)‖²
// where the anchors (vertices the expressions do not move, e.g. ICT's rigid set) follow
// the source displacement d. The normal matrix depends only on the target neutral, so it
// is factorised once per identity and reused for every expression and coordinate.
// Transferring onto the source itself reproduces the source deformation exactly.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <vector>

namespace mien {

class DeformationTransfer {
 public:
  // Factorises the system of one target identity.
  DeformationTransfer(const Eigen::Matrix3Xd& source_neutral,
                      const Eigen::Matrix3Xd& target_neutral, const Eigen::Matrix3Xi& triangles,
                      const std::vector<int>& anchors);
  ~DeformationTransfer();
  DeformationTransfer(const DeformationTransfer&) = delete;
  DeformationTransfer& operator=(const DeformationTransfer&) = delete;

  // The target neutral deformed as the source neutral deforms into `source_deformed`.
  Eigen::Matrix3Xd transfer(const Eigen::Matrix3Xd& source_deformed) const;

 private:
  struct Solver;
  std::unique_ptr<Solver> solver_;
};

}  // namespace mien
