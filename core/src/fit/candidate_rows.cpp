#include "fit/candidate_rows.hpp"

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
  identity_slabs_.resize(3 * I * U, E);
  for (Eigen::Index u = 0; u < U; ++u)
    identity_slabs_.middleRows(3 * I * u, 3 * I) = model.identity_map(vertices_[u]);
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

void CandidateRows::expression_basis_transposed(const std::vector<int>& vertex_ids,
                                                Eigen::MatrixXd& out) const {
  if (!covers(vertex_ids)) {
    out = model_->expression_basis(gamma_, vertex_ids).transpose();
    return;
  }
  out.resize(basis_.rows(), 3 * static_cast<Eigen::Index>(vertex_ids.size()));
  for (size_t k = 0; k < vertex_ids.size(); ++k)
    out.middleCols<3>(3 * static_cast<Eigen::Index>(k)) =
        basis_.middleCols<3>(3 * static_cast<Eigen::Index>(index_of_[vertex_ids[k]]));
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
    // Three dot products: a 3 × E matrix–vector product went through Eigen's general GEMV,
    // whose set-up cost more than its 3E multiplications (the energy and the contour step
    // evaluate every frame's landmarks and chains this way).
    const Eigen::Index row = 3 * static_cast<Eigen::Index>(index_of_[vertex_ids[k]]);
    points.col(static_cast<Eigen::Index>(k)) =
        mean_.segment<3>(row) + Eigen::Vector3d(basis_.col(row).dot(beta),
                                                basis_.col(row + 1).dot(beta),
                                                basis_.col(row + 2).dot(beta));
  }
  return points;
}

Eigen::MatrixXd CandidateRows::identity_basis(const Eigen::VectorXd& beta,
                                              const std::vector<int>& vertex_ids) const {
  if (!covers(vertex_ids)) return model_->identity_basis(beta, vertex_ids);
  const int I = model_->identity_modes();
  Eigen::MatrixXd basis(3 * static_cast<Eigen::Index>(vertex_ids.size()), I);
  for (size_t k = 0; k < vertex_ids.size(); ++k) {
    const auto slab = identity_slabs_.middleRows(
        3 * I * static_cast<Eigen::Index>(index_of_[vertex_ids[k]]), 3 * I);
    for (int c = 0; c < 3; ++c)
      basis.row(3 * static_cast<Eigen::Index>(k) + c).noalias() =
          (slab.middleRows(c * I, I) * beta).transpose();
  }
  return basis;
}

Eigen::Map<const Eigen::MatrixXd> CandidateRows::batch_frame(const Eigen::MatrixXd& batch,
                                                             Eigen::Index j) const {
  const int I = model_->identity_modes();
  return {batch.col(j).data(), I, batch.rows() / I};
}

void CandidateRows::identity_bases_transposed(const std::vector<Eigen::VectorXd>& beta,
                                              const std::vector<std::vector<int>>& vertex_ids,
                                              int begin, int end, Eigen::MatrixXd& out) const {
  const int E = model_->expression_modes(), I = model_->identity_modes();
  const int n = end - begin;
  if (n <= 0) return;
  const auto K = static_cast<Eigen::Index>(vertex_ids[begin].size());
  const Eigen::Index slab_rows = 3 * I;  // one vertex's identity rows, x's then y's then z's
  out.resize(slab_rows * K, n);
  bool all_covered = true;
  for (int t = begin; t < end; ++t) all_covered = all_covered && covers(vertex_ids[t]);
  if (!all_covered) {
    for (int j = 0; j < n; ++j)
      Eigen::Map<Eigen::MatrixXd>(out.col(j).data(), I, 3 * K) =
          identity_basis(beta[begin + j], vertex_ids[begin + j]).transpose();
    return;
  }
  Eigen::MatrixXd betas(E, n);
  for (int j = 0; j < n; ++j) betas.col(j) = beta[begin + j];
  const auto candidate = [&](int j, Eigen::Index k) {
    return static_cast<Eigen::Index>(index_of_[vertex_ids[begin + j][k]]);
  };
  const auto shared = [&](Eigen::Index k) {  // landmark k on one vertex in the whole batch
    for (int j = 1; j < n; ++j)
      if (vertex_ids[begin + j][k] != vertex_ids[begin][k]) return false;
    return true;
  };

  Eigen::MatrixXd gathered, rows;
  std::vector<int> frames;  // of the current group, relative to begin
  std::vector<char> done(static_cast<size_t>(n));
  for (Eigen::Index k = 0; k < K;) {
    if (shared(k)) {
      // The run of shared landmarks from k whose candidates follow each other (the
      // landmarks' own vertices come first among the candidates, in landmark order).
      Eigen::Index last = k;
      while (last + 1 < K && shared(last + 1) && candidate(0, last + 1) == candidate(0, last) + 1)
        ++last;
      const Eigen::Index count = last - k + 1;
      out.middleRows(slab_rows * k, slab_rows * count).noalias() =
          identity_slabs_.middleRows(slab_rows * candidate(0, k), slab_rows * count) * betas;
      k = last + 1;
      continue;
    }
    std::fill(done.begin(), done.end(), 0);
    for (int first = 0; first < n; ++first) {
      if (done[first]) continue;
      // The frames from `first` on whose landmark k sits on the same vertex.
      const int vertex = vertex_ids[begin + first][k];
      frames.clear();
      for (int j = first; j < n; ++j)
        if (!done[j] && vertex_ids[begin + j][k] == vertex) frames.push_back(j), done[j] = 1;
      gathered.resize(E, static_cast<Eigen::Index>(frames.size()));
      for (size_t i = 0; i < frames.size(); ++i) gathered.col(i) = betas.col(frames[i]);
      rows.noalias() = identity_slabs_.middleRows(slab_rows * candidate(first, k), slab_rows) * gathered;
      for (size_t i = 0; i < frames.size(); ++i)
        out.col(frames[i]).segment(slab_rows * k, slab_rows) = rows.col(i);
    }
    ++k;
  }
}

}  // namespace mien::fitting
