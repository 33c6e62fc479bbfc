// The model's rows at every vertex a landmark can be matched to (the landmarks' starting
// vertices and both contour chains), contracted with one identity γ: s = s̄ + B β there.
// Every step of the fit evaluates these rows for every frame with the same γ; contracting
// the 3N × E × I core once per γ instead of once per frame and step was half of the fit's
// time. Private to core/.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "mien/face_model.hpp"

namespace mien::fitting {

class CandidateRows {
 public:
  CandidateRows() = default;
  CandidateRows(const FaceModel& model, const std::vector<int>& vertices);

  // The rows for γ, recontracted only when γ is neither of the last two asked for (a trial
  // step's γ and the state's alternate). The cache is mutable: the fit is single-threaded
  // and the steps see the problem as const.
  const CandidateRows& for_identity(const Eigen::VectorXd& gamma) const;

  // As FaceModel's functions of the same names, for candidate vertices (others fall back to
  // the model): 3K × E, 3K, and 3 × K.
  Eigen::MatrixXd expression_basis(const std::vector<int>& vertex_ids) const;
  Eigen::VectorXd mean_rows(const std::vector<int>& vertex_ids) const;
  Eigen::Matrix3Xd vertices(const Eigen::VectorXd& beta, const std::vector<int>& vertex_ids) const;
  // As FaceModel::identity_basis (V ×β β at the vertices, 3K × I), which does not depend
  // on γ: from a double-precision copy of the core at the candidates, one contiguous
  // (3I × E) matrix–vector product per vertex. Reading the float core per frame and step
  // was a fifth of the fit's time.
  Eigen::MatrixXd identity_basis(const Eigen::VectorXd& beta,
                                 const std::vector<int>& vertex_ids) const;
  // identity_basis for frames [begin, end) of `beta` and `vertex_ids` into out[0 .. end −
  // begin): the frames that put a landmark on the same vertex share one matrix product,
  // so each vertex's copy of the core is read once per batch rather than once per frame.
  static constexpr int kBatchFrames = 32;  // the batch the steps ask for
  void identity_bases(const std::vector<Eigen::VectorXd>& beta,
                      const std::vector<std::vector<int>>& vertex_ids, int begin, int end,
                      std::vector<Eigen::MatrixXd>& out) const;

 private:
  const FaceModel* model_ = nullptr;
  std::vector<int> vertices_;
  std::vector<int> index_of_;  // per model vertex: its place in vertices_, or −1
  Eigen::VectorXd mean_;       // 3U
  // 3I × E per candidate, side by side (3I × EU): column e of vertex u holds the identity
  // rows of its x, y, z (I each) at the unit expression e. (Linear in β in both layouts.)
  Eigen::MatrixXd identity_slabs_;
  mutable Eigen::VectorXd gamma_;
  // E × 3U for gamma_: transposed, so that a vertex's three rows are contiguous columns
  // (a vertex's position is three dot products over memory read in order).
  mutable Eigen::MatrixXd basis_;
  mutable Eigen::VectorXd other_gamma_;  // the one before, kept for a switch back
  mutable Eigen::MatrixXd other_basis_;
  bool covers(const std::vector<int>& vertex_ids) const;
};

}  // namespace mien::fitting
