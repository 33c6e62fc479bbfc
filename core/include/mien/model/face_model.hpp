// The multilinear (expression × identity) face model of the paper's Eq. 1,
//     s = s̄ + V ×β β ×γ γ,
// with s the 3N shape vector (x1, y1, z1, ..., xN, yN, zN) in centimetres, V the core
// tensor (3N × E × I), β the expression and γ the identity coefficients.
//
// Two layouts share this interface:
//  - bilinear: a dense core from the uncentred HOSVD of ICT expressions transferred onto
//    sampled identities (the default model; see mien/model/builder.hpp), s̄ = 0, the neutral β
//    and every training γ scaled to a first coordinate of 1 (the fit's gauge);
//  - additive: the exact embedding of ICT-FaceKit's own linear model, β = [1, b],
//    γ = [1, w]: V[:,0,0] = 0, V[:,k,0] = expression delta k, V[:,0,j] = identity mode j,
//    and zero elsewhere, so that s = neutral + Σ w·ID + Σ b·EX when β0 = γ0 = 1. Stored
//    sparse (the dense core would be 3N × 54 × 101).
//
// Index conventions: vertex and landmark indices are 0-based. iBUG-68 landmark k (0-based)
// is point k+1 of the 1-based iBUG/Multi-PIE markup. The paper's 66 points are the 68
// without the inner mouth corners: 0-based 60 and 64 (1-based 61 and 65).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace mien {

enum class ModelLayout : uint32_t { bilinear = 0, additive = 1 };

class FaceModel {
 public:
  // --- sizes ------------------------------------------------------------------------
  ModelLayout layout() const { return layout_; }
  int vertex_count() const { return static_cast<int>(mean_.size() / 3); }
  int expression_modes() const { return expression_modes_; }  // E, the length of β
  int identity_modes() const { return identity_modes_; }      // I, the length of γ

  // --- evaluation (all rows, or only the chosen vertices) ------------------------------
  // The full shape s(β, γ), 3 × N, centimetres.
  Eigen::Matrix3Xd shape(const Eigen::VectorXd& beta, const Eigen::VectorXd& gamma) const;
  // Rows of s(β, γ) for the chosen vertices only, 3 × k, without building the full mesh.
  Eigen::Matrix3Xd vertices(const Eigen::VectorXd& beta, const Eigen::VectorXd& gamma,
                            const std::vector<int>& vertex_ids) const;
  // s̄ at the chosen vertices, stacked as a 3k vector (x, y, z per vertex).
  Eigen::VectorXd mean_rows(const std::vector<int>& vertex_ids) const;
  // (V ×γ γ) restricted to the chosen vertices: 3k × E. With it, s = s̄ + (V ×γ γ) β, the
  // linear map of the expression step (Eq. 16).
  Eigen::MatrixXd expression_basis(const Eigen::VectorXd& gamma,
                                   const std::vector<int>& vertex_ids) const;
  // (V ×β β) restricted to the chosen vertices: 3k × I. With it, s = s̄ + (V ×β β) γ, the
  // linear map of the identity step (Eq. 9).
  Eigen::MatrixXd identity_basis(const Eigen::VectorXd& beta,
                                 const std::vector<int>& vertex_ids) const;
  // The same as a linear map of β at one vertex: the 3I × E matrix whose product with β is
  // the vertex's three identity_basis rows, stacked (x's I, then y's, then z's).
  Eigen::MatrixXd identity_map(int vertex) const;

  // --- coefficients with a meaning ----------------------------------------------------
  // β of the neutral expression (β0 of Eq. 25).
  const Eigen::VectorXd& neutral_expression() const { return neutral_expression_; }
  // The ICT expression names (ARKit style, e.g. "mouthSmile_L"), and β of each at full
  // strength on the mean identity's expression space.
  const std::vector<std::string>& expression_names() const { return expression_names_; }
  Eigen::VectorXd named_expression(const std::string& name) const;  // throws on unknown name
  // β of the named expression i (row i of the named-expression table; not the neutral).
  Eigen::VectorXd named_expression(int index) const;  // throws on an index out of range
  // β0 + Σ w_k (β_k − β0): the neutral plus named expressions at the given strengths.
  Eigen::VectorXd mix_expressions(const std::vector<std::pair<std::string, double>>& weights) const;
  // Mean over the named expressions of ‖β_name − β_neutral‖²: the size of one whole expression
  // in β units (1 in the additive layout; the fit's expression λ's are per this unit).
  double mean_squared_expression_delta() const;
  // γ of the mean identity and of each training identity (§5.3 uses them as targets).
  const Eigen::VectorXd& mean_identity() const { return mean_identity_; }
  int training_identity_count() const { return static_cast<int>(training_identities_.rows()); }
  Eigen::VectorXd training_identity(int index) const;  // throws on an index out of range

  // --- topology -------------------------------------------------------------------------
  const Eigen::Matrix3Xi& triangles() const { return triangles_; }
  // Area-weighted per-vertex normals of a shape (3 × N, unit length).
  Eigen::Matrix3Xd vertex_normals(const Eigen::Matrix3Xd& shape) const;
  const std::vector<int>& landmarks_ibug68() const { return landmarks_; }
  std::vector<int> landmarks_66() const;
  // Contour candidate chains (the extended jawlines), ordered from the top of the jaw down
  // to the chin. "right" is the subject's right, which iBUG points 0-7 follow; "left"
  // is points 9-16.
  const std::vector<int>& contour_right() const { return contour_right_; }
  const std::vector<int>& contour_left() const { return contour_left_; }

  // --- provenance -----------------------------------------------------------------------
  // JSON text written by the builder: source data checksums, options, mode energies,
  // reconstruction errors. Shown by `mien model info`.
  const std::string& metadata_json() const { return metadata_json_; }
  // The builder's name for the model ("default", "additive", ...), from the metadata; empty
  // when the metadata has none (or is not JSON: a model from a foreign builder).
  std::string name() const;
  // CRC-32 of the model file's payload: identifies the model in sidecars.
  uint32_t checksum() const { return checksum_; }

  // The stored arrays as they are (float32), for the file writer.
  const Eigen::VectorXf& mean_values() const { return mean_; }
  const std::vector<float>& core_values() const { return core_; }

 private:
  friend class FaceModelData;  // builder and file reader fill the fields below

  ModelLayout layout_ = ModelLayout::bilinear;
  int expression_modes_ = 0;
  int identity_modes_ = 0;
  Eigen::VectorXf mean_;  // s̄, 3N
  // bilinear: V row-major by shape row: core_[(r * E + e) * I + i].
  // additive: expression deltas then identity modes, each row-major by shape row:
  //           core_[r * (E-1) + k] = EX_{k+1}[r], core_[3N*(E-1) + r * (I-1) + j] = ID_{j+1}[r].
  std::vector<float> core_;
  Eigen::VectorXd neutral_expression_;
  std::vector<std::string> expression_names_;
  Eigen::MatrixXd named_expressions_;  // one row of β per name
  Eigen::VectorXd mean_identity_;
  Eigen::MatrixXd training_identities_;  // one row of γ per training identity
  Eigen::Matrix3Xi triangles_;
  std::vector<int> landmarks_;
  std::vector<int> contour_right_;
  std::vector<int> contour_left_;
  std::string metadata_json_;
  uint32_t checksum_ = 0;
};

// Gives the builder and the file reader write access to a FaceModel's fields; nobody else
// needs it, and the model is immutable once made.
class FaceModelData {
 public:
  explicit FaceModelData(FaceModel& model) : model_(model) {}
  ModelLayout& layout() { return model_.layout_; }
  int& expression_modes() { return model_.expression_modes_; }
  int& identity_modes() { return model_.identity_modes_; }
  Eigen::VectorXf& mean() { return model_.mean_; }
  std::vector<float>& core() { return model_.core_; }
  Eigen::VectorXd& neutral_expression() { return model_.neutral_expression_; }
  std::vector<std::string>& expression_names() { return model_.expression_names_; }
  Eigen::MatrixXd& named_expressions() { return model_.named_expressions_; }
  Eigen::VectorXd& mean_identity() { return model_.mean_identity_; }
  Eigen::MatrixXd& training_identities() { return model_.training_identities_; }
  Eigen::Matrix3Xi& triangles() { return model_.triangles_; }
  std::vector<int>& landmarks() { return model_.landmarks_; }
  std::vector<int>& contour_right() { return model_.contour_right_; }
  std::vector<int>& contour_left() { return model_.contour_left_; }
  std::string& metadata_json() { return model_.metadata_json_; }
  uint32_t& checksum() { return model_.checksum_; }

 private:
  FaceModel& model_;
};

}  // namespace mien
