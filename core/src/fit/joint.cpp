// The joint Levenberg–Marquardt refinement that follows the coordinate descent. The plain
// descent of Algorithm 1 crawls along a valley: weak perspective cannot tell the face's size
// from the camera's scale (and the first identity modes nearly scale the face), and in the
// bilinear model β and γ trade a common factor; each step alone can only move across that
// valley. A step in all unknowns together follows it.
#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>

#include "fit/problem.hpp"
#include "mien/fit/banded_solver.hpp"

namespace mien::fitting {
namespace {

constexpr double kRadian = M_PI / 180.0;

// d(R X)/d(angle) for R = Rz(roll) Ry(yaw) Rx(pitch), angles in radians.
void rotation_derivatives(const Pose& pose, Eigen::Matrix3d& d_pitch, Eigen::Matrix3d& d_yaw,
                          Eigen::Matrix3d& d_roll) {
  const double p = pose.pitch_degrees * kRadian, y = pose.yaw_degrees * kRadian,
               r = pose.roll_degrees * kRadian;
  Eigen::Matrix3d rx, ry, rz, dx, dy, dz;
  rx << 1, 0, 0, 0, std::cos(p), -std::sin(p), 0, std::sin(p), std::cos(p);
  ry << std::cos(y), 0, std::sin(y), 0, 1, 0, -std::sin(y), 0, std::cos(y);
  rz << std::cos(r), -std::sin(r), 0, std::sin(r), std::cos(r), 0, 0, 0, 1;
  dx << 0, 0, 0, 0, -std::sin(p), -std::cos(p), 0, std::cos(p), -std::sin(p);
  dy << -std::sin(y), 0, std::cos(y), 0, 0, 0, -std::cos(y), 0, -std::sin(y);
  dz << -std::sin(r), -std::cos(r), 0, std::cos(r), -std::sin(r), 0, 0, 0, 0;
  d_pitch = rz * ry * dx;
  d_yaw = rz * dy * rx;
  d_roll = dz * ry * rx;
}

Pose moved(const Pose& pose, const Eigen::Ref<const Eigen::VectorXd>& step) {
  Pose p = pose;
  p.pitch_degrees += step(0) / kRadian;
  p.yaw_degrees += step(1) / kRadian;
  p.roll_degrees += step(2) / kRadian;
  p.scale += step(3);
  p.translation += step.segment<2>(4);
  return p;
}

}  // namespace

bool JointLevenbergMarquardt::step(const Problem& problem, State& state, bool settled,
                                   Energy& current) {
  const FaceModel& model = *problem.model;
  const int f = problem.free_begin;
  const int e_free = model.expression_modes() - f;
  const int i_free = model.identity_modes() - f;
  const int n = 6 + e_free;  // unknowns per frame: pose, then the free β
  const int count = problem.frame_count();
  const int k_count = problem.landmark_count();
  const bool temporal = problem.lambda_velocity > 0 || problem.lambda_acceleration > 0;
  const auto weights = effective_weights(problem, state);

  // Gauss–Newton system of the energy that majorises the robust one at the current point:
  // frame blocks A (banded), border B (frames × γ), corner C (γ × γ); gradients a, c.
  BlockBandedMatrix& a = frames_;
  if (a.blocks() != count || a.block_size() != n || a.bandwidth() != (temporal ? 2 : 0))
    a = BlockBandedMatrix(count, n, temporal ? 2 : 0);
  else
    a.set_zero();
  // Each frame's rows of the border are assigned once below (zeroing all of it first was a
  // pass over T·n·I doubles, 18 MB at T = 1,000 and I = 51, for every step).
  BlockBandedCholesky::RowMajorMatrix& border = border_;
  border.resize(static_cast<Eigen::Index>(count) * n, i_free);
  Eigen::MatrixXd corner = problem.lambda_identity * Eigen::MatrixXd::Identity(i_free, i_free);
  Eigen::VectorXd& grad_frames = gradient_frames_;
  grad_frames.setZero(static_cast<Eigen::Index>(count) * n);
  Eigen::VectorXd grad_gamma =
      problem.lambda_identity * (state.gamma.tail(i_free) - problem.identity_centre);

  // The frame's Jacobian, transposed ((n + I_free) × 2K: landmark k's two rows, scaled by √w,
  // are columns 2k and 2k + 1, so that each is written contiguously), and its residual.
  Eigen::MatrixXd& jacobian_t = jacobian_t_;
  jacobian_t.resize(n + i_free, 2 * k_count);
  Eigen::MatrixXd normal(n + i_free, n + i_free);
  Eigen::VectorXd stacked_residual(2 * k_count), gradient(n + i_free);
  constexpr int kBatch = CandidateRows::kBatchFrames;
  for (int t = 0; t < count; ++t) {
    if (t % kBatch == 0)
      problem.candidate_rows.identity_bases_transposed(state.beta, state.vertices, t,
                                                       std::min(count, t + kBatch), identity_rows_);
    const Eigen::Index row = static_cast<Eigen::Index>(t) * n;
    Eigen::MatrixXd& diagonal = a.block(t, t);
    diagonal.bottomRightCorner(e_free, e_free).diagonal().array() += problem.lambda_expression;
    grad_frames.segment(row + 6, e_free) +=
        problem.lambda_expression * (state.beta[t].tail(e_free) - problem.expression_centre);
    if (!problem.frames[t].observed) {
      diagonal.topLeftCorner<6, 6>().diagonal().array() += 1.0;  // no data: the pose step stays 0
      border.middleRows(row, n).setZero();
      continue;
    }
    const Pose& pose = state.pose[t];
    const Eigen::Matrix<double, 2, 3> p = projection_matrix(pose);
    Eigen::Matrix3d d_pitch, d_yaw, d_roll;
    rotation_derivatives(pose, d_pitch, d_yaw, d_roll);
    const CandidateRows& rows = problem.rows(state.gamma);
    rows.expression_basis_transposed(state.vertices[t], expression_t_);          // E × 3K
    const auto identity_t = problem.candidate_rows.batch_frame(identity_rows_, t % kBatch);  // I × 3K
    const Eigen::Matrix3Xd shape = rows.vertices(state.beta[t], state.vertices[t]);
    for (int k = 0; k < k_count; ++k) {
      const double w = weights[t](k);
      if (w <= 0) {
        jacobian_t.middleCols<2>(2 * k).setZero();
        stacked_residual.segment<2>(2 * k).setZero();
        continue;
      }
      const double root = std::sqrt(w);
      const Eigen::Vector3d x = shape.col(k);
      const Eigen::Vector2d residual = p * x + pose.translation - problem.frames[t].points.col(k);
      const auto flip_scale = [&](const Eigen::Vector3d& v) {
        return Eigen::RowVector2d(pose.scale * v.x(), -pose.scale * v.y());
      };
      auto jacobian = jacobian_t.middleCols<2>(2 * k);
      jacobian.row(0) = root * flip_scale(d_pitch * x);
      jacobian.row(1) = root * flip_scale(d_yaw * x);
      jacobian.row(2) = root * flip_scale(d_roll * x);
      jacobian.row(3) = root * (p * x).transpose() / pose.scale;
      jacobian.row(4) = Eigen::RowVector2d(root, 0);
      jacobian.row(5) = Eigen::RowVector2d(0, root);
      // √w p · (the landmark's 3 basis rows), as three column operations on the transposed bases.
      const auto e_cols = expression_t_.middleCols<3>(3 * k).bottomRows(e_free);
      const auto i_cols = identity_t.middleCols<3>(3 * k).bottomRows(i_free);
      for (int r = 0; r < 2; ++r) {
        const Eigen::RowVector3d q = root * p.row(r);
        jacobian.col(r).segment(6, e_free) =
            q(0) * e_cols.col(0) + q(1) * e_cols.col(1) + q(2) * e_cols.col(2);
        jacobian.col(r).tail(i_free) =
            q(0) * i_cols.col(0) + q(1) * i_cols.col(1) + q(2) * i_cols.col(2);
      }
      stacked_residual.segment<2>(2 * k) = root * residual;
    }
    // JᵀJ: its lower triangle only (half the flops), which is all the blocks keep.
    normal.setZero();
    normal.selfadjointView<Eigen::Lower>().rankUpdate(jacobian_t);
    gradient.noalias() = jacobian_t * stacked_residual;
    diagonal.triangularView<Eigen::Lower>() += normal.topLeftCorner(n, n);
    border.middleRows(row, n) = normal.bottomLeftCorner(i_free, n).transpose();
    corner.triangularView<Eigen::Lower>() += normal.bottomRightCorner(i_free, i_free);
    grad_frames.segment(row, n) += gradient.head(n);
    grad_gamma += gradient.tail(i_free);
  }
  if (temporal) {  // exact second derivatives of E_e, and its gradient
    auto add_difference = [&](int first, const std::vector<double>& c, double lambda) {
      Eigen::VectorXd difference = Eigen::VectorXd::Zero(e_free);
      for (size_t i = 0; i < c.size(); ++i) difference += c[i] * state.beta[first + i].tail(e_free);
      for (size_t i = 0; i < c.size(); ++i) {
        grad_frames.segment(static_cast<Eigen::Index>(first + i) * n + 6, e_free) +=
            lambda * c[i] * difference;
        for (size_t j = 0; j <= i; ++j)
          a.block(first + static_cast<int>(i), first + static_cast<int>(j))
              .bottomRightCorner(e_free, e_free)
              .diagonal()
              .array() += lambda * c[i] * c[j];
      }
    };
    for (int t = 0; t + 1 < count; ++t) add_difference(t, {-1, 1}, problem.lambda_velocity);
    for (int t = 0; t + 2 < count; ++t) add_difference(t, {-1, 2, -1}, problem.lambda_acceleration);
  }

  corner.triangularView<Eigen::StrictlyUpper>() = corner.transpose();
  const double before = current.total();
  for (int attempt = 0; attempt < 12; ++attempt) {
    // Marquardt's scaling: damping × the diagonal.
    Eigen::MatrixXd damped_corner = corner;
    damped_corner.diagonal() *= 1.0 + damping_;
    Eigen::VectorXd step_frames, step_gamma;
    try {
      // Schur complement on γ: (C − Bᵀ A⁻¹ B) δγ = −c + Bᵀ A⁻¹ a, then A δx = −a − B δγ.
      // With A = L Lᵀ and [Y y] = L⁻¹ [B a] (forward substitution only), Bᵀ A⁻¹ B = Yᵀ Y
      // and Bᵀ A⁻¹ a = Yᵀ y; δx = −L⁻ᵀ (y + Y δγ) is then one backward pass with a single
      // right-hand side, where A⁻¹ [B a] would take one with all of them.
      factor_.factorize(a, 1.0 + damping_);
      solved_.resize(border.rows(), i_free + 1);
      solved_ << border, grad_frames;
      if (!problem.fit_identity) solved_.leftCols(i_free).setZero();
      factor_.forward_in_place(solved_);
      const auto y_border = solved_.leftCols(i_free);
      const auto y_gradient = solved_.col(i_free);
      if (problem.fit_identity) {
        Eigen::MatrixXd schur = damped_corner;  // its lower triangle is all LDLT reads
        schur.selfadjointView<Eigen::Lower>().rankUpdate(y_border.transpose(), -1.0);
        step_gamma = schur.ldlt().solve(-grad_gamma + y_border.transpose() * y_gradient);
      } else {
        step_gamma = Eigen::VectorXd::Zero(i_free);  // γ is given (the first-frame baseline)
      }
      step_frames = -(y_gradient + y_border * step_gamma);
      factor_.backward_in_place(step_frames);
    } catch (const std::exception&) {
      damping_ *= 10;
      continue;
    }
    State trial = state;
    trial.gamma.tail(i_free) += step_gamma;
    bool valid = true;
    for (int t = 0; t < count; ++t) {
      const Eigen::Index row = static_cast<Eigen::Index>(t) * n;
      trial.beta[t].tail(e_free) += step_frames.segment(row + 6, e_free);
      if (problem.frames[t].observed)
        trial.pose[t] = moved(state.pose[t], step_frames.segment(row, 6));
      valid = valid && trial.pose[t].scale > 0;
    }
    if (valid) {
      interpolate_unobserved_poses(problem, trial);
      if (const Energy after = energy(problem, trial); after.total() < before) {
        state = std::move(trial);
        current = after;
        damping_ = std::max(damping_ / (settled ? 10.0 : 3.0), 1e-12);
        return true;
      }
    }
    damping_ *= 10;
  }
  return false;
}

}  // namespace mien::fitting
