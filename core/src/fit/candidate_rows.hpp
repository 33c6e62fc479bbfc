// The model's rows at every vertex a landmark can be matched to (the landmarks' starting
// vertices and both contour chains), contracted with one identity γ: s = s̄ + B β there.
// Every step of the fit evaluates these rows for every frame with the same γ; contracting
// the 3N × E × I core once per γ instead of once per frame and step was half of the fit's
// time. Private to core/.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "mien/model/face_model.hpp"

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
  // the model): 3K, 3 × K, and (V ×β β at the vertices, which does not depend on γ) 3K × I.
  Eigen::VectorXd mean_rows(const std::vector<int>& vertex_ids) const;
  Eigen::Matrix3Xd vertices(const Eigen::VectorXd& beta, const std::vector<int>& vertex_ids) const;
  Eigen::MatrixXd identity_basis(const Eigen::VectorXd& beta,
                                 const std::vector<int>& vertex_ids) const;

  // The steps read the bases transposed: a landmark's x, y and z rows are then three
  // contiguous columns, and its two projected Jacobian rows are three column operations
  // (68 tiny 2×3 · 3×n products per frame, each reading rows 3K apart, were a tenth of the
  // fit's time). FaceModel::expression_basis(γ, vertex_ids)ᵀ into `out` (E × 3K):
  void expression_basis_transposed(const std::vector<int>& vertex_ids, Eigen::MatrixXd& out) const;
  // identity_basis(β_t, vertex_ids[t])ᵀ (I × 3K) for the frames t in [begin, end) of one
  // batch, into column t − begin of `out` ((3I·K) × (end − begin); batch_frame views one).
  // From a double-precision copy of the core at the candidates: the landmarks that sit on
  // the same vertex in every frame of the batch (all but the moving contours) are one
  // matrix product over consecutive candidates, the others one per (landmark, vertex), so
  // the core is read once per batch rather than once per frame.
  static constexpr int kBatchFrames = 32;  // the batch the steps ask for
  void identity_bases_transposed(const std::vector<Eigen::VectorXd>& beta,
                                 const std::vector<std::vector<int>>& vertex_ids, int begin,
                                 int end, Eigen::MatrixXd& out) const;
  // Frame j of such a batch: I × 3K.
  Eigen::Map<const Eigen::MatrixXd> batch_frame(const Eigen::MatrixXd& batch, Eigen::Index j) const;

 private:
  const FaceModel* model_ = nullptr;
  std::vector<int> vertices_;
  std::vector<int> index_of_;  // per model vertex: its place in vertices_, or −1
  Eigen::VectorXd mean_;       // 3U
  // 3I × E per candidate, stacked (3IU × E): rows 3Iu .. 3I(u + 1) of column e hold the
  // identity rows of vertex u's x, y, z (I each) at the unit expression e, so that a run of
  // candidates is one block of rows. (Linear in β in both layouts.)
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
