#include "mien/model/face_model.hpp"

#include <Eigen/Geometry>

#include <algorithm>

#include "base/json_fields.hpp"
#include "mien/base/error.hpp"

namespace mien {
namespace {

void check_length(const Eigen::VectorXd& v, int expected, const char* name) {
  if (v.size() != expected)
    throw Error({{}, {}, name}, "has " + std::to_string(v.size()) +
                                    " coefficients, the model has " + std::to_string(expected));
}

void check_vertex(int vertex, int count) {
  if (vertex < 0 || vertex >= count)
    throw Error({{}, {}, "vertex"}, std::to_string(vertex) + " is outside the model's " +
                                        std::to_string(count) + " vertices");
}

}  // namespace

Eigen::Matrix3Xd FaceModel::shape(const Eigen::VectorXd& beta, const Eigen::VectorXd& gamma) const {
  std::vector<int> all(vertex_count());
  for (int v = 0; v < vertex_count(); ++v) all[v] = v;
  return vertices(beta, gamma, all);
}

namespace {

// Calls row(r, out) for each shape row r of the chosen vertices (x, y, z of each) with
// `out` its row in the result, after checking every vertex id.
template <typename Row>
void for_each_shape_row(const std::vector<int>& vertex_ids, int vertex_count, Row row) {
  for (size_t k = 0; k < vertex_ids.size(); ++k) {
    check_vertex(vertex_ids[k], vertex_count);
    for (int c = 0; c < 3; ++c)
      row(3 * static_cast<size_t>(vertex_ids[k]) + c, static_cast<Eigen::Index>(3 * k + c));
  }
}

}  // namespace

Eigen::MatrixXd FaceModel::expression_basis(const Eigen::VectorXd& gamma,
                                            const std::vector<int>& vertex_ids) const {
  check_length(gamma, identity_modes_, "gamma");
  const int E = expression_modes_, I = identity_modes_;
  Eigen::MatrixXd basis(3 * vertex_ids.size(), E);
  for_each_shape_row(vertex_ids, vertex_count(), [&](size_t r, Eigen::Index out) {
    if (layout_ == ModelLayout::bilinear) {
      // V_r is E × I (row-major); (V ×γ γ)_r = V_r γ, one dot product per expression mode.
      // (A product with the cast slab would convert it into a temporary per row.)
      const float* slab = core_.data() + r * E * I;
      for (int e = 0; e < E; ++e)
        basis(out, e) =
            Eigen::Map<const Eigen::VectorXf>(slab + e * I, I).cast<double>().dot(gamma);
      return;
    }
    const float* ex = core_.data() + r * (E - 1);
    const float* id = core_.data() + mean_.size() * (E - 1) + r * (I - 1);
    double identity_part = 0;
    for (int j = 1; j < I; ++j) identity_part += gamma(j) * id[j - 1];
    basis(out, 0) = identity_part;
    for (int e = 1; e < E; ++e) basis(out, e) = gamma(0) * ex[e - 1];
  });
  return basis;
}

Eigen::MatrixXd FaceModel::identity_basis(const Eigen::VectorXd& beta,
                                          const std::vector<int>& vertex_ids) const {
  check_length(beta, expression_modes_, "beta");
  const int E = expression_modes_, I = identity_modes_;
  Eigen::MatrixXd basis(3 * vertex_ids.size(), I);
  Eigen::VectorXd row(I);
  for_each_shape_row(vertex_ids, vertex_count(), [&](size_t r, Eigen::Index out) {
    if (layout_ == ModelLayout::bilinear) {
      // (V ×β β)_r = βᵀ V_r, accumulated over the slab's rows in the order they lie in memory.
      const float* slab = core_.data() + r * E * I;
      row.setZero();
      for (int e = 0; e < E; ++e)
        row.noalias() +=
            beta(e) * Eigen::Map<const Eigen::VectorXf>(slab + e * I, I).cast<double>();
      basis.row(out) = row.transpose();
      return;
    }
    const float* ex = core_.data() + r * (E - 1);
    const float* id = core_.data() + mean_.size() * (E - 1) + r * (I - 1);
    double expression_part = 0;
    for (int e = 1; e < E; ++e) expression_part += beta(e) * ex[e - 1];
    basis(out, 0) = expression_part;
    for (int j = 1; j < I; ++j) basis(out, j) = beta(0) * id[j - 1];
  });
  return basis;
}

Eigen::MatrixXd FaceModel::identity_map(int vertex) const {
  check_vertex(vertex, vertex_count());
  const int E = expression_modes_, I = identity_modes_;
  Eigen::MatrixXd map = Eigen::MatrixXd::Zero(3 * I, E);
  for (int c = 0; c < 3; ++c) {
    const size_t r = 3 * static_cast<size_t>(vertex) + c;
    if (layout_ == ModelLayout::bilinear) {
      // V_r row-major E × I: column e of the map is row e of V_r.
      map.middleRows(c * I, I) =
          Eigen::Map<const Eigen::MatrixXf>(core_.data() + r * E * I, I, E).cast<double>();
      continue;
    }
    // Additive: identity row 0 is Σ_e β_e ΔE_e, rows j ≥ 1 are β0 ΔI_j.
    const float* ex = core_.data() + r * (E - 1);
    const float* id = core_.data() + mean_.size() * (E - 1) + r * (I - 1);
    for (int e = 1; e < E; ++e) map(c * I, e) = ex[e - 1];
    for (int j = 1; j < I; ++j) map(c * I + j, 0) = id[j - 1];
  }
  return map;
}

Eigen::VectorXd FaceModel::mean_rows(const std::vector<int>& vertex_ids) const {
  Eigen::VectorXd rows(3 * vertex_ids.size());
  for_each_shape_row(vertex_ids, vertex_count(),
                     [&](size_t r, Eigen::Index out) { rows(out) = mean_(r); });
  return rows;
}

Eigen::Matrix3Xd FaceModel::vertices(const Eigen::VectorXd& beta, const Eigen::VectorXd& gamma,
                                     const std::vector<int>& vertex_ids) const {
  check_length(beta, expression_modes_, "beta");
  const Eigen::VectorXd rows = mean_rows(vertex_ids) + expression_basis(gamma, vertex_ids) * beta;
  return Eigen::Map<const Eigen::Matrix3Xd>(rows.data(), 3,
                                            static_cast<Eigen::Index>(vertex_ids.size()));
}

Eigen::VectorXd FaceModel::named_expression(const std::string& name) const {
  const auto found = std::find(expression_names_.begin(), expression_names_.end(), name);
  if (found == expression_names_.end())
    throw Error({{}, {}, "expression"}, "'" + name + "' is not one of the model's " +
                                            std::to_string(expression_names_.size()) +
                                            " expressions");
  return named_expression(static_cast<int>(found - expression_names_.begin()));
}

Eigen::VectorXd FaceModel::named_expression(int index) const {
  if (index < 0 || index >= named_expressions_.rows())
    throw Error({{}, {}, "expression"}, "index " + std::to_string(index) + " is outside 0.." +
                                            std::to_string(named_expressions_.rows() - 1));
  return named_expressions_.row(index).transpose();
}

Eigen::VectorXd FaceModel::training_identity(int index) const {
  if (index < 0 || index >= training_identities_.rows())
    throw Error({{}, {}, "identity"}, "training identity " + std::to_string(index) +
                                          " is outside 0.." +
                                          std::to_string(training_identities_.rows() - 1));
  return training_identities_.row(index).transpose();
}

Eigen::VectorXd FaceModel::mix_expressions(
    const std::vector<std::pair<std::string, double>>& weights) const {
  Eigen::VectorXd beta = neutral_expression_;
  for (const auto& [name, weight] : weights)
    beta += weight * (named_expression(name) - neutral_expression_);
  return beta;
}

double FaceModel::mean_squared_expression_delta() const {
  if (named_expressions_.rows() == 0) return 1.0;
  return (named_expressions_.rowwise() - neutral_expression_.transpose())
      .rowwise()
      .squaredNorm()
      .mean();
}

std::vector<int> FaceModel::landmarks_66() const {
  std::vector<int> points;
  for (int k = 0; k < static_cast<int>(landmarks_.size()); ++k)
    if (k != 60 && k != 64) points.push_back(landmarks_[k]);
  return points;
}

Eigen::Matrix3Xd FaceModel::vertex_normals(const Eigen::Matrix3Xd& shape) const {
  Eigen::Matrix3Xd normals = Eigen::Matrix3Xd::Zero(3, shape.cols());
  for (Eigen::Index t = 0; t < triangles_.cols(); ++t) {
    const Eigen::Vector3d a = shape.col(triangles_(0, t)), b = shape.col(triangles_(1, t)),
                          c = shape.col(triangles_(2, t));
    const Eigen::Vector3d area_normal = (b - a).cross(c - a);  // length = twice the area
    for (int k = 0; k < 3; ++k) normals.col(triangles_(k, t)) += area_normal;
  }
  for (Eigen::Index v = 0; v < normals.cols(); ++v) {
    const double length = normals.col(v).norm();
    if (length > 0) normals.col(v) /= length;
  }
  return normals;
}

}  // namespace mien

namespace mien {

std::string FaceModel::name() const {
  json_fields::Json meta;
  try {
    meta = json_fields::parse_text(metadata_json_, "the model's metadata");
  } catch (const Error&) {
    return "";
  }
  if (!meta.is_object() || !meta.contains("name") || !meta["name"].is_string()) return "";
  return meta["name"].get<std::string>();
}

}  // namespace mien
