#include "mien/model/pose.hpp"

#include <ceres/jet.h>
#include <ceres/tiny_solver.h>
#include <ceres/tiny_solver_autodiff_function.h>

#include <Eigen/SVD>
#include <cmath>

namespace mien {
namespace {

constexpr double kDegrees = 180.0 / M_PI;

// R = Rz(roll) Ry(yaw) Rx(pitch) for any scalar type (doubles and Ceres jets).
template <typename T>
Eigen::Matrix<T, 3, 3> rotation(const T& pitch, const T& yaw, const T& roll) {
  using std::cos;
  using std::sin;
  Eigen::Matrix<T, 3, 3> rx, ry, rz;
  rx << T(1), T(0), T(0), T(0), cos(pitch), -sin(pitch), T(0), sin(pitch), cos(pitch);
  ry << cos(yaw), T(0), sin(yaw), T(0), T(1), T(0), -sin(yaw), T(0), cos(yaw);
  rz << cos(roll), -sin(roll), T(0), sin(roll), cos(roll), T(0), T(0), T(0), T(1);
  return rz * ry * rx;
}

// Residuals √w_k (x_k − y_k) over the six parameters pitch, yaw, roll (radians), scale, tx, ty.
struct PoseResiduals {
  const Eigen::Matrix3Xd& model;
  const Eigen::Matrix2Xd& image;
  Eigen::VectorXd root_weights;

  int NumResiduals() const { return static_cast<int>(2 * model.cols()); }

  template <typename T>
  bool operator()(const T* p, T* residuals) const {
    const Eigen::Matrix<T, 3, 3> r = rotation(p[0], p[1], p[2]);
    for (Eigen::Index k = 0; k < model.cols(); ++k) {
      const Eigen::Matrix<T, 3, 1> x = r * model.col(k).cast<T>();
      residuals[2 * k] = root_weights(k) * (p[3] * x(0) + p[4] - image(0, k));
      residuals[2 * k + 1] = root_weights(k) * (-p[3] * x(1) + p[5] - image(1, k));
    }
    return true;
  }
};

Eigen::Matrix<double, 6, 1> parameters_of(const Pose& pose) {
  Eigen::Matrix<double, 6, 1> p;
  p << pose.pitch_degrees / kDegrees, pose.yaw_degrees / kDegrees, pose.roll_degrees / kDegrees,
      pose.scale, pose.translation.x(), pose.translation.y();
  return p;
}

Pose pose_of(const Eigen::Matrix<double, 6, 1>& p) {
  return {p(0) * kDegrees, p(1) * kDegrees, p(2) * kDegrees, p(3), {p(4), p(5)}};
}

}  // namespace

Pose interpolate_pose(const Pose& before, const Pose& after, double after_weight) {
  const auto mix = [&](double a, double b) { return a + after_weight * (b - a); };
  Pose pose = before;
  pose.pitch_degrees = mix(before.pitch_degrees, after.pitch_degrees);
  pose.yaw_degrees = mix(before.yaw_degrees, after.yaw_degrees);
  pose.roll_degrees = mix(before.roll_degrees, after.roll_degrees);
  pose.scale = mix(before.scale, after.scale);
  pose.translation = before.translation + after_weight * (after.translation - before.translation);
  return pose;
}

Eigen::Matrix3d rotation_matrix(const Pose& pose) {
  return rotation(pose.pitch_degrees / kDegrees, pose.yaw_degrees / kDegrees,
                  pose.roll_degrees / kDegrees);
}

Eigen::Matrix<double, 2, 3> projection_matrix(const Pose& pose) {
  const Eigen::Matrix3d r = rotation_matrix(pose);
  Eigen::Matrix<double, 2, 3> p;
  p.row(0) = pose.scale * r.row(0);
  p.row(1) = -pose.scale * r.row(1);
  // Only when the pixels are not square: with 1, the matrix stays bit for bit what it was.
  if (pose.pixel_aspect != 1) p.row(0) /= pose.pixel_aspect;
  return p;
}

Pose with_pixel_aspect(const Pose& square, double pixel_aspect) {
  Pose pose = square;
  if (pixel_aspect == 1) return pose;
  pose.translation.x() /= pixel_aspect;
  pose.pixel_aspect = pixel_aspect;
  return pose;
}

Eigen::Matrix2Xd project(const Pose& pose, const Eigen::Matrix3Xd& points) {
  return (projection_matrix(pose) * points).colwise() + pose.translation;
}

double pose_cost(const Pose& pose, const Eigen::Matrix3Xd& model_points,
                 const Eigen::Matrix2Xd& image_points, const Eigen::VectorXd& weights) {
  return ((project(pose, model_points) - image_points).colwise().squaredNorm().transpose().array() *
          weights.array())
      .sum();
}

Pose estimate_pose_linear(const Eigen::Matrix3Xd& model_points,
                          const Eigen::Matrix2Xd& image_points, const Eigen::VectorXd& weights) {
  // Weighted least squares for the affine camera: [A | t] with x = A X + t.
  Eigen::Matrix4d normal = Eigen::Matrix4d::Zero();
  Eigen::Matrix<double, 4, 2> rhs = Eigen::Matrix<double, 4, 2>::Zero();
  for (Eigen::Index k = 0; k < model_points.cols(); ++k) {
    Eigen::Vector4d h;
    h << model_points.col(k), 1.0;
    normal += weights(k) * h * h.transpose();
    rhs += weights(k) * h * image_points.col(k).transpose();
  }
  const Eigen::Matrix<double, 4, 2> solution = normal.ldlt().solve(rhs);
  Eigen::Matrix<double, 2, 3> affine = solution.topRows<3>().transpose();
  affine.row(1) *= -1;  // undo F: rows of scale · R(0:2, :)
  // Nearest matrix with orthonormal rows, times the mean singular value.
  // Dynamic sizes: GCC 12 reports a false maybe-uninitialized in the fixed-size JacobiSVD.
  const Eigen::MatrixXd affine_dynamic = affine;
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(affine_dynamic, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const double scale = svd.singularValues().mean();
  const Eigen::MatrixXd orthonormal = svd.matrixU() * svd.matrixV().leftCols(2).transpose();
  const Eigen::Matrix<double, 2, 3> rows = orthonormal;
  Eigen::Matrix3d r;
  r.row(0) = rows.row(0);
  r.row(1) = rows.row(1);
  r.row(2) = rows.row(0).cross(rows.row(1));
  // Angles of R = Rz(roll) Ry(yaw) Rx(pitch).
  Pose pose;
  pose.yaw_degrees = std::asin(std::clamp(-r(2, 0), -1.0, 1.0)) * kDegrees;
  pose.pitch_degrees = std::atan2(r(2, 1), r(2, 2)) * kDegrees;
  pose.roll_degrees = std::atan2(r(1, 0), r(0, 0)) * kDegrees;
  pose.scale = scale;
  pose.translation = solution.row(3).transpose();
  return pose;
}

Pose fit_pose(const Eigen::Matrix3Xd& model_points, const Eigen::Matrix2Xd& image_points,
              const Eigen::VectorXd& weights, const Pose& initial) {
  PoseResiduals residuals{model_points, image_points, weights.cwiseMax(0.0).cwiseSqrt()};
  using Function = ceres::TinySolverAutoDiffFunction<PoseResiduals, Eigen::Dynamic, 6>;
  Function function(residuals);
  ceres::TinySolver<Function> solver;
  solver.options.max_num_iterations = 30;
  solver.options.function_tolerance = 1e-12;
  solver.options.gradient_tolerance = 1e-12;
  solver.options.parameter_tolerance = 1e-12;
  Eigen::Matrix<double, 6, 1> p = parameters_of(initial);
  solver.Solve(function, &p);
  const Pose fitted = pose_of(p);
  // TinySolver only accepts cost-lowering steps; keep the start if rounding says otherwise.
  if (!(pose_cost(fitted, model_points, image_points, weights) <=
        pose_cost(initial, model_points, image_points, weights)))
    return initial;
  return fitted;
}

}  // namespace mien
