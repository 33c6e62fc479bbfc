#include "fit_candidate_rows.hpp"

#include <algorithm>

namespace mien::fitting {

CandidateRows::CandidateRows(const FaceModel& model, const std::vector<int>& vertices)
    : model_(&model), index_of_(static_cast<size_t>(model.vertex_count()), -1) {
  for (int v : vertices)
    if (v >= 0 && v < model.vertex_count() && index_of_[v] < 0) {
      index_of_[v] = static_cast<int>(vertices_.size());
      vertices_.push_back(v);
    }
  mean_ = model.mean_rows(vertices_);
  const int E = model.expression_modes(), I = model.identity_modes();
  const auto U = static_cast<Eigen::Index>(vertices_.size());
  identity_slabs_.resize(3 * I, E * U);
  for (Eigen::Index u = 0; u < U; ++u)
    identity_slabs_.middleCols(u * E, E) = model.identity_map(vertices_[u]);
}

const CandidateRows& CandidateRows::for_identity(const Eigen::VectorXd& gamma) const {
  const auto same = [&](const Eigen::VectorXd& g) {
    return g.size() == gamma.size() && g == gamma;
  };
  if (same(gamma_)) return *this;
  std::swap(gamma_, other_gamma_);
  std::swap(basis_, other_basis_);
  if (!same(gamma_)) {
    basis_ = model_->expression_basis(gamma, vertices_).transpose();
    gamma_ = gamma;
  }
  return *this;
}

bool CandidateRows::covers(const std::vector<int>& vertex_ids) const {
  return std::all_of(vertex_ids.begin(), vertex_ids.end(), [&](int v) {
    return v >= 0 && v < static_cast<int>(index_of_.size()) && index_of_[v] >= 0;
  });
}

Eigen::MatrixXd CandidateRows::expression_basis(const std::vector<int>& vertex_ids) const {
  if (!covers(vertex_ids)) return model_->expression_basis(gamma_, vertex_ids);
  Eigen::MatrixXd rows(3 * static_cast<Eigen::Index>(vertex_ids.size()), basis_.rows());
  for (size_t k = 0; k < vertex_ids.size(); ++k)
    rows.middleRows<3>(3 * static_cast<Eigen::Index>(k)) =
        basis_.middleCols<3>(3 * static_cast<Eigen::Index>(index_of_[vertex_ids[k]])).transpose();
  return rows;
}

Eigen::VectorXd CandidateRows::mean_rows(const std::vector<int>& vertex_ids) const {
  if (!covers(vertex_ids)) return model_->mean_rows(vertex_ids);
  Eigen::VectorXd rows(3 * static_cast<Eigen::Index>(vertex_ids.size()));
  for (size_t k = 0; k < vertex_ids.size(); ++k)
    rows.segment<3>(3 * static_cast<Eigen::Index>(k)) =
        mean_.segment<3>(3 * static_cast<Eigen::Index>(index_of_[vertex_ids[k]]));
  return rows;
}

Eigen::Matrix3Xd CandidateRows::vertices(const Eigen::VectorXd& beta,
                                         const std::vector<int>& vertex_ids) const {
  if (!covers(vertex_ids)) return model_->vertices(beta, gamma_, vertex_ids);
  Eigen::Matrix3Xd points(3, static_cast<Eigen::Index>(vertex_ids.size()));
  for (size_t k = 0; k < vertex_ids.size(); ++k) {
    const Eigen::Index row = 3 * static_cast<Eigen::Index>(index_of_[vertex_ids[k]]);
    points.col(static_cast<Eigen::Index>(k)) =
        mean_.segment<3>(row) + basis_.middleCols<3>(row).transpose() * beta;
  }
  return points;
}

Eigen::MatrixXd CandidateRows::identity_basis(const Eigen::VectorXd& beta,
                                              const std::vector<int>& vertex_ids) const {
  if (!covers(vertex_ids)) return model_->identity_basis(beta, vertex_ids);
  const int E = model_->expression_modes(), I = model_->identity_modes();
  Eigen::MatrixXd basis(3 * static_cast<Eigen::Index>(vertex_ids.size()), I);
  for (size_t k = 0; k < vertex_ids.size(); ++k) {
    const auto slab =
        identity_slabs_.middleCols(static_cast<Eigen::Index>(index_of_[vertex_ids[k]]) * E, E);
    for (int c = 0; c < 3; ++c)
      basis.row(3 * static_cast<Eigen::Index>(k) + c).noalias() =
          (slab.middleRows(c * I, I) * beta).transpose();
  }
  return basis;
}

void CandidateRows::identity_bases(const std::vector<Eigen::VectorXd>& beta,
                                   const std::vector<std::vector<int>>& vertex_ids, int begin,
                                   int end, std::vector<Eigen::MatrixXd>& out) const {
  const int E = model_->expression_modes(), I = model_->identity_modes();
  const int n = end - begin;
  out.resize(std::max<size_t>(out.size(), static_cast<size_t>(n)));
  bool all_covered = true;
  for (int t = begin; t < end; ++t) all_covered = all_covered && covers(vertex_ids[t]);
  if (!all_covered || n <= 0) {
    for (int t = begin; t < end; ++t) out[t - begin] = identity_basis(beta[t], vertex_ids[t]);
    return;
  }
  const auto K = static_cast<Eigen::Index>(vertex_ids[begin].size());
  for (int j = 0; j < n; ++j) out[j].resize(3 * K, I);
  Eigen::MatrixXd betas(E, n);
  for (int j = 0; j < n; ++j) betas.col(j) = beta[begin + j];

  Eigen::MatrixXd gathered, rows;
  std::vector<int> frames;  // of the current group, relative to begin
  std::vector<char> done(static_cast<size_t>(n));
  for (Eigen::Index k = 0; k < K; ++k) {
    std::fill(done.begin(), done.end(), 0);
    for (int first = 0; first < n; ++first) {
      if (done[first]) continue;
      // The frames from `first` on whose landmark k sits on the same vertex.
      const int vertex = vertex_ids[begin + first][k];
      frames.clear();
      for (int j = first; j < n; ++j)
        if (!done[j] && vertex_ids[begin + j][k] == vertex) frames.push_back(j), done[j] = 1;
      const auto slab =
          identity_slabs_.middleCols(static_cast<Eigen::Index>(index_of_[vertex]) * E, E);
      if (static_cast<int>(frames.size()) == n) {
        rows.noalias() = slab * betas;
      } else {
        gathered.resize(E, static_cast<Eigen::Index>(frames.size()));
        for (size_t i = 0; i < frames.size(); ++i) gathered.col(i) = betas.col(frames[i]);
        rows.noalias() = slab * gathered;
      }
      for (size_t i = 0; i < frames.size(); ++i)
        for (int c = 0; c < 3; ++c)
          out[frames[i]].row(3 * k + c) = rows.col(i).segment(c * I, I).transpose();
    }
  }
}

}  // namespace mien::fitting
