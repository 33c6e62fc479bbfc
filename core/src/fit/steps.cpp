// The four steps of Algorithm 1. Each lowers the energy of fit/energy.cpp or leaves it:
// the pose by Levenberg–Marquardt, the contour by choosing, per landmark, the best of its
// candidates (the current vertex among them), γ and β by exact minimisation of the
// quadratic that majorises the robust energy at the current residuals.
#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <tuple>

#include "fit/problem.hpp"
#include "mien/fit/banded_solver.hpp"

namespace mien::fitting {
namespace {

// For frame t: Mᵀ, the projection of the transposed basis `basis_t` (n × 3K) as n × 2K (the
// columns 2k, 2k + 1 are landmark k's two rows of M), and the 2K vector of what is fixed
// (projected mean + translation − observation), so residual = M c + offset.
void projected_system(const Problem& problem, const State& state, int t,
                      const Eigen::Ref<const Eigen::MatrixXd>& basis_t, Eigen::MatrixXd& m_t,
                      Eigen::VectorXd& offset) {
  const int k_count = problem.landmark_count();
  const Eigen::Matrix<double, 2, 3> p = projection_matrix(state.pose[t]);
  const Eigen::VectorXd mean = problem.rows(state.gamma).mean_rows(state.vertices[t]);
  m_t.resize(basis_t.rows(), 2 * k_count);
  offset.resize(2 * k_count);
  for (int k = 0; k < k_count; ++k) {
    for (int r = 0; r < 2; ++r)
      m_t.col(2 * k + r) = p(r, 0) * basis_t.col(3 * k) + p(r, 1) * basis_t.col(3 * k + 1) +
                           p(r, 2) * basis_t.col(3 * k + 2);
    offset.segment<2>(2 * k) =
        p * mean.segment<3>(3 * k) + state.pose[t].translation - problem.frames[t].points.col(k);
  }
}

// Adds the frame's weighted normal equations for the free coefficients (fixed ones move to
// the right-hand side): A += Mfᵀ Ω Mf, b −= Mfᵀ Ω (offset + Mc c_fixed). Only A's lower
// triangle is formed (half the flops), which is all the solvers read.
void accumulate(const Eigen::MatrixXd& m_t, const Eigen::VectorXd& offset,
                const Eigen::VectorXd& weights, const Eigen::VectorXd& coefficients, int free_begin,
                Eigen::Ref<Eigen::MatrixXd> a, Eigen::Ref<Eigen::VectorXd> b) {
  const Eigen::Index free = m_t.rows() - free_begin;
  Eigen::VectorXd fixed = offset;
  if (free_begin > 0)
    fixed.noalias() += m_t.topRows(free_begin).transpose() * coefficients.head(free_begin);
  Eigen::VectorXd root_omega(m_t.cols());
  for (Eigen::Index k = 0; k < weights.size(); ++k)
    root_omega(2 * k) = root_omega(2 * k + 1) = std::sqrt(weights(k));
  const Eigen::MatrixXd weighted_t = m_t.bottomRows(free) * root_omega.asDiagonal();  // (Ω^½ Mf)ᵀ
  a.selfadjointView<Eigen::Lower>().rankUpdate(weighted_t);
  b.noalias() -= weighted_t * (root_omega.asDiagonal() * fixed);
}

}  // namespace

void fit_poses(const Problem& problem, State& state) {
  const auto weights = effective_weights(problem, state);
  for (int t = 0; t < problem.frame_count(); ++t) {
    if (!problem.frames[t].observed) continue;
    const Eigen::Matrix3Xd points =
        problem.rows(state.gamma).vertices(state.beta[t], state.vertices[t]);
    state.pose[t] = fit_pose(points, problem.frames[t].points, weights[t], state.pose[t]);
  }
  interpolate_unobserved_poses(problem, state);
}

void interpolate_unobserved_poses(const Problem& problem, State& state) {
  const int count = problem.frame_count();
  std::vector<int> observed;
  for (int t = 0; t < count; ++t)
    if (problem.frames[t].observed) observed.push_back(t);
  if (observed.empty()) return;
  size_t next = 0;
  for (int t = 0; t < count; ++t) {
    state.pose_interpolated[t] = !problem.frames[t].observed;
    if (problem.frames[t].observed) {
      ++next;
      continue;
    }
    const int after = next < observed.size() ? observed[next] : observed.back();
    const int before = next > 0 ? observed[next - 1] : observed.front();
    const double u = after == before ? 0.0 : static_cast<double>(t - before) / (after - before);
    const Pose &a = state.pose[before], &b = state.pose[after];
    Pose& p = state.pose[t];
    p.pitch_degrees = (1 - u) * a.pitch_degrees + u * b.pitch_degrees;
    p.yaw_degrees = (1 - u) * a.yaw_degrees + u * b.yaw_degrees;
    p.roll_degrees = (1 - u) * a.roll_degrees + u * b.roll_degrees;
    p.scale = (1 - u) * a.scale + u * b.scale;
    p.translation = (1 - u) * a.translation + u * b.translation;
  }
}

// A chain vertex counts as visible up to this far behind the silhouette (cos 84°): the normals
// are the neutral mean face's, not the fitted face's. With 0, a real shot's contour landmarks
// kept hopping between iterations (40 iterations without converging on franck's smile).
constexpr double kGrazingCosine = 0.1;

int update_contours(const Problem& problem, State& state) {
  if (!problem.update_contours) return 0;
  int changed = 0;
  const FaceModel& model = *problem.model;
  for (int t = 0; t < problem.frame_count(); ++t) {
    const FrameLandmarks& frame = problem.frames[t];
    if (!frame.observed) continue;
    // Model z points at the camera: a chain vertex whose rotated normal points away is on
    // the far side of the silhouette (hidden) when the head turns, so it is not a candidate.
    const Eigen::RowVector3d toward_camera = rotation_matrix(state.pose[t]).row(2);
    const Eigen::RowVectorXd facing_right = toward_camera * problem.contour_right_normals;
    const Eigen::RowVectorXd facing_left = toward_camera * problem.contour_left_normals;
    for (const auto& [landmarks, chain, facing] :
         {std::tuple{&problem.contour_right, &model.contour_right(), &facing_right},
          std::tuple{&problem.contour_left, &model.contour_left(), &facing_left}}) {
      const Eigen::Matrix2Xd candidates =
          project(state.pose[t], problem.rows(state.gamma).vertices(state.beta[t], *chain));
      for (int k : *landmarks) {
        if (frame.weights(k) <= 0) continue;
        // The current vertex competes too: re-matching can only lower this landmark's term.
        const int current_vertex = state.vertices[t][k];
        const Eigen::Matrix2Xd current = project(
            state.pose[t], problem.rows(state.gamma).vertices(state.beta[t], {current_vertex}));
        double best = robust_rho((current.col(0) - frame.points.col(k)).norm(), problem.huber_px);
        for (Eigen::Index c = 0; c < candidates.cols(); ++c) {
          if (problem.contour_visible_only && (*facing)(c) < -kGrazingCosine) continue;
          const double cost =
              robust_rho((candidates.col(c) - frame.points.col(k)).norm(), problem.huber_px);
          if (cost < best) best = cost, state.vertices[t][k] = (*chain)[c];
        }
        changed += state.vertices[t][k] != current_vertex;
      }
    }
  }
  return changed;
}

void fit_identity(const Problem& problem, State& state) {
  if (!problem.fit_identity) return;
  const int f = problem.free_begin;
  const int free = static_cast<int>(state.gamma.size()) - f;
  Eigen::MatrixXd a = problem.lambda_identity * Eigen::MatrixXd::Identity(free, free);
  Eigen::VectorXd b = problem.lambda_identity * problem.identity_centre;
  const auto weights = effective_weights(problem, state);
  Eigen::MatrixXd m_t, identity_rows;
  Eigen::VectorXd offset;
  constexpr int kBatch = CandidateRows::kBatchFrames;
  const int count = problem.frame_count();
  for (int t = 0; t < count; ++t) {
    if (t % kBatch == 0)
      problem.candidate_rows.identity_bases_transposed(state.beta, state.vertices, t,
                                                       std::min(count, t + kBatch), identity_rows);
    if (!problem.frames[t].observed) continue;
    projected_system(problem, state, t, problem.candidate_rows.batch_frame(identity_rows, t % kBatch),
                     m_t, offset);
    accumulate(m_t, offset, weights[t], state.gamma, f, a, b);
  }
  state.gamma.tail(free) = a.ldlt().solve(b);
}

void fit_expressions(const Problem& problem, State& state) {
  const int f = problem.free_begin;
  const int free = problem.model->expression_modes() - f;
  const int count = problem.frame_count();
  const bool temporal = problem.lambda_velocity > 0 || problem.lambda_acceleration > 0;
  BlockBandedMatrix a(count, free, temporal ? 2 : 0);
  Eigen::VectorXd b = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(count) * free);
  const auto weights = effective_weights(problem, state);
  Eigen::MatrixXd basis_t, m_t;
  Eigen::VectorXd offset;
  for (int t = 0; t < count; ++t) {
    a.add_identity(t, t, problem.lambda_expression);
    b.segment(static_cast<Eigen::Index>(t) * free, free) =
        problem.lambda_expression * problem.expression_centre;
    if (!problem.frames[t].observed) continue;
    problem.rows(state.gamma).expression_basis_transposed(state.vertices[t], basis_t);
    projected_system(problem, state, t, basis_t, m_t, offset);
    accumulate(m_t, offset, weights[t], state.beta[t], f, a.block(t, t),
               b.segment(static_cast<Eigen::Index>(t) * free, free));
  }
  // λ1 K1ᵀK1 ⊗ I and λ2 K2ᵀK2 ⊗ I (Eq. 20-23), row by row of K1 and K2.
  auto add_difference = [&](int first, const std::vector<double>& c, double lambda) {
    for (size_t i = 0; i < c.size(); ++i)
      for (size_t j = 0; j <= i; ++j)
        a.add_identity(first + static_cast<int>(i), first + static_cast<int>(j),
                       lambda * c[i] * c[j]);
  };
  if (temporal) {
    for (int t = 0; t + 1 < count; ++t) add_difference(t, {-1, 1}, problem.lambda_velocity);
    for (int t = 0; t + 2 < count; ++t) add_difference(t, {-1, 2, -1}, problem.lambda_acceleration);
  }
  const Eigen::VectorXd solution = solve_block_banded(a, b);
  for (int t = 0; t < count; ++t)
    state.beta[t].tail(free) = solution.segment(static_cast<Eigen::Index>(t) * free, free);
}

}  // namespace mien::fitting
