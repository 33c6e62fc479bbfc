// The energy of Eq. 3-7 and the state the descent starts from.
#include <cmath>

#include "fit/problem.hpp"

namespace mien::fitting {

double robust_rho(double r, double huber_px) {
  if (huber_px <= 0 || r <= huber_px) return r * r;
  return 2 * huber_px * r - huber_px * huber_px;
}

double robust_weight(double r, double huber_px) {
  if (huber_px <= 0 || r <= huber_px) return 1.0;
  return huber_px / r;
}

State initial_state(const Problem& problem, const Eigen::VectorXd& gamma) {
  // The paper starts from β = 0 and a random γ; we start from the model's neutral
  // expression and the given identity (the mean unless a baseline fixes one): deterministic,
  // and already a face, so the closed-form pose is meaningful from the first frame.
  const FaceModel& model = *problem.model;
  State state;
  state.gamma = gamma;
  state.beta.assign(problem.frame_count(), model.neutral_expression());
  state.vertices.assign(problem.frame_count(), problem.initial_vertices);
  state.pose.resize(problem.frame_count());
  state.pose_interpolated.assign(problem.frame_count(), false);
  const Eigen::Matrix3Xd face =
      model.vertices(model.neutral_expression(), gamma, problem.initial_vertices);
  for (int t = 0; t < problem.frame_count(); ++t)
    if (problem.frames[t].observed)
      state.pose[t] =
          estimate_pose_linear(face, problem.frames[t].points, problem.frames[t].weights);
  interpolate_unobserved_poses(problem, state);
  return state;
}

Eigen::Matrix2Xd residuals(const Problem& problem, const State& state, int t) {
  const Eigen::Matrix3Xd points =
      problem.rows(state.gamma).vertices(state.beta[t], state.vertices[t]);
  return project(state.pose[t], points) - problem.frames[t].points;
}

std::vector<Eigen::VectorXd> effective_weights(const Problem& problem, const State& state) {
  std::vector<Eigen::VectorXd> weights(problem.frame_count());
  for (int t = 0; t < problem.frame_count(); ++t) {
    weights[t] = problem.frames[t].weights;
    if (!problem.frames[t].observed || problem.huber_px <= 0) continue;
    const Eigen::VectorXd r = residuals(problem, state, t).colwise().norm().transpose();
    for (Eigen::Index k = 0; k < r.size(); ++k)
      weights[t](k) *= robust_weight(r(k), problem.huber_px);
  }
  return weights;
}

Energy energy(const Problem& problem, const State& state) {
  Energy e;
  const int f = problem.free_begin;
  for (int t = 0; t < problem.frame_count(); ++t) {
    const FrameLandmarks& frame = problem.frames[t];
    if (frame.observed) {
      const Eigen::VectorXd r = residuals(problem, state, t).colwise().norm().transpose();
      for (Eigen::Index k = 0; k < r.size(); ++k)
        if (frame.weights(k) > 0)
          e.fitting += 0.5 * frame.weights(k) * robust_rho(r(k), problem.huber_px);
    }
    const auto free_beta = [&](int s) { return state.beta[s].tail(state.beta[s].size() - f); };
    e.expression_prior +=
        0.5 * problem.lambda_expression * (free_beta(t) - problem.expression_centre).squaredNorm();
    if (t >= 1)
      e.temporal += 0.5 * problem.lambda_velocity * (free_beta(t) - free_beta(t - 1)).squaredNorm();
    if (t >= 2)
      e.temporal += 0.5 * problem.lambda_acceleration *
                    (free_beta(t) - 2 * free_beta(t - 1) + free_beta(t - 2)).squaredNorm();
  }
  e.identity_prior =
      0.5 * problem.lambda_identity *
      (state.gamma.tail(state.gamma.size() - f) - problem.identity_centre).squaredNorm();
  return e;
}

}  // namespace mien::fitting
